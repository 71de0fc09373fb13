# A 10 cm vertical step down across the path: crossed without falling.
name: step-down-10cm-hexapod3
robot: hexapod3
duration: 120
levels: {posture: true, terrain: true, movement: true}
terrain:
  - {type: step, x: 0.35, height: -0.10}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 0.8}
# the criteria of its ctest case (tests/sim/paper_experiments_test.cc), with the goal
expect:
  fell: false
  rule1_commanded_violations: {equals: 0}
