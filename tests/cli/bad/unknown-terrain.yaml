name: bad
robot: genghis2
terrain:
  - {type: lava, x: 1}
