# A 10 cm vertical step down across the path: crossed without falling.
name: step-down-10cm-genghis2
robot: genghis2
duration: 120
levels: {posture: true, terrain: true, movement: true}
terrain:
  - {type: step, x: 0.35, height: -0.10}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 0.8}
