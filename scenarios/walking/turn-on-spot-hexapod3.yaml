# Turning on the spot: opposite strokes on the two sides (the paper: about 8 deg/s).
name: turn-on-spot-hexapod3
robot: hexapod3
duration: 30
levels: {posture: true, terrain: true, movement: true}
commands:
  - {t: 0, speed: 0, turn: 1}
goal: none
