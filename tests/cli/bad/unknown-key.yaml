name: bad
robot: genghis2
speed: 3
