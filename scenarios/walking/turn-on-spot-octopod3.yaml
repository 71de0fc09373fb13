# Turning on the spot with eight legs: opposite strokes on the two sides.
name: turn-on-spot-octopod3
robot: octopod3
duration: 30
levels: {posture: true, terrain: true, movement: true}
commands:
  - {t: 0, speed: 0, turn: 1}
goal: none
