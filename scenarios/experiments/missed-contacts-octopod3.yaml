# Smooth ground with 5% of contact detections missed, eight legs: the two groups of four resynchronise.
name: missed-contacts-octopod3
robot: octopod3
duration: 30
levels: {posture: true, terrain: true, movement: true}
faults: {missed_contact_rate: 0.05}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
# the criteria of its ctest case (tests/sim/paper_experiments_test.cc) but the tripod
# fraction, which is not a result measure
expect:
  fell: false
  rule1_commanded_violations: {equals: 0}
