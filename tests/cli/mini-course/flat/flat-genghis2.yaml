# A tiny course for the bench test: short runs, two families.
name: mini-flat-genghis2
robot: genghis2
difficulty: 1
duration: 6
levels: {posture: true, terrain: true, movement: true, drive: false}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 0.06}
