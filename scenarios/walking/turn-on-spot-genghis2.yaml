# Turning on the spot: opposite strokes on the two sides (the paper: about 8 deg/s).
name: turn-on-spot-genghis2
robot: genghis2
duration: 30
levels: {posture: true, terrain: true, movement: true}
commands:
  - {t: 0, speed: 0, turn: 1}
goal: none
# the criteria of its ctest cases (tests/sim/movement_experiments_test.cc, TurnsOnTheSpot and
# TurnsOnTheSpotGenghis2): the spot is a 5 cm square rather than a 5 cm circle
expect:
  fell: false
  mean_yaw_rate_deg_s: {at_least: 8.5}
  displacement.x: {above: -0.05, below: 0.05}
  displacement.y: {above: -0.05, below: 0.05}
  rule1_violations: {equals: 0}
