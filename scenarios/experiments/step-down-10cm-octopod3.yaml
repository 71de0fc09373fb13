# A 10 cm vertical step down across the path, eight legs: crossed without falling.
name: step-down-10cm-octopod3
robot: octopod3
duration: 120
levels: {posture: true, terrain: true, movement: true}
terrain:
  - {type: step, x: 0.35, height: -0.10}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 0.8}
