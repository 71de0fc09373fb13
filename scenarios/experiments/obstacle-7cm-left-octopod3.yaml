# A 7 cm high obstacle under the left legs only (the paper's Figure 7), eight legs: the left legs
# climb onto it, skipping.
name: obstacle-7cm-left-octopod3
robot: octopod3
duration: 120
levels: {posture: true, terrain: true, movement: true}
terrain:
  - {type: box, center: [0.60, 0.25], size: [0.40, 0.30], height: 0.07}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 0.9}
