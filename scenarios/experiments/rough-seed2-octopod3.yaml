# Rough random ground, cells up to 2 cm above or below the plane, seed 2, eight legs: reaches the
# goal without falling.
name: rough-seed2-octopod3
robot: octopod3
seed: 2
duration: 180
levels: {posture: true, terrain: true, movement: true}
terrain:
  - {type: rough, x: [0.25, 1.5], amplitude: 0.02, cell: 0.08}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 0.9}
# the criteria of its ctest case (tests/sim/paper_experiments_test.cc), with the goal
expect:
  fell: false
  rule1_commanded_violations: {equals: 0}
