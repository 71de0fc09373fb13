name: bad
robot: genghis2
levels: {movement: true}
