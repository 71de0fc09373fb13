# A 7 cm high obstacle under the left legs only (Figure 7): the left legs climb onto it, skipping.
name: obstacle-7cm-left-genghis2
robot: genghis2
duration: 120
levels: {posture: true, terrain: true, movement: true}
terrain:
  - {type: box, center: [0.60, 0.25], size: [0.40, 0.30], height: 0.07}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 0.9}
# the criteria of its ctest case (tests/sim/paper_experiments_test.cc,
# Genghis2.ItsLeftLegsSkipOntoASevenCentimetreObstacleAndItReachesTheGoal), with the goal: the
# front left leg, which meets the obstacle first, skips
expect:
  fell: false
  rule1_commanded_violations: {equals: 0}
  skips.1: {at_least: 1}
