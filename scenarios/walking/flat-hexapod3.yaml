# Smooth ground, the whole controller (posture, terrain, movement), full speed ahead.
name: flat-hexapod3
robot: hexapod3
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
