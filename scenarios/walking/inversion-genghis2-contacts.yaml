# A sudden forward-to-backward command at t = 12 s (the paper's Figure 6): every token is
# exchanged, the legs that had begun a step undo it, and the robot walks back. genghis2 with
# foot switches (inversion-genghis2.yaml is the paper's load-sensing robot).
name: inversion-genghis2-contacts
robot: genghis2-contacts
duration: 30
levels: {posture: true, terrain: true, movement: true}
commands:
  - {t: 0, speed: 1, turn: 0}
  - {t: 12, speed: -1, turn: 0}
goal: none
# the criteria of its ctest case (tests/sim/movement_experiments_test.cc, Inversion) but that it
# walks back past where it inverted, which is not a result measure
expect:
  fell: false
  direction_inversions: {equals: 1}
  rule1_violations: {equals: 0}
