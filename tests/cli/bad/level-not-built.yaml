name: bad
robot: genghis2
levels: {drive: true}
