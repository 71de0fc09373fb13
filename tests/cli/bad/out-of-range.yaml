name: bad
robot: genghis2
commands:
  - {t: 0, speed: 2, turn: 0}
