name: bad
robot: [genghis2
