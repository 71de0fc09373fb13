# Rough random ground for the 3-joint robot, cells up to 4 cm above or below the plane (8 cm
# peak to peak; hexapod3 stands 10 cm tall), seed 2: reaches the goal without falling.
name: rough-4cm-seed2-hexapod3
robot: hexapod3
seed: 2
duration: 180
levels: {posture: true, terrain: true, movement: true}
terrain:
  - {type: rough, x: [0.25, 1.5], amplitude: 0.04, cell: 0.08}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 0.9}
# the criteria of its ctest case (tests/sim/paper_experiments_test.cc), with the goal
expect:
  fell: false
  rule1_commanded_violations: {equals: 0}
