# One leg (leg 1, front left) over a hole more than 12 cm deep: the paper's robot accommodated
# a depth of more than 12 cm. With the dimensions the paper gives (legs about 10 cm, 8 cm of
# body clearance with the legs vertical) a foot reaches only 8 cm below the belly, so this
# model cannot put the foot down at the bottom (pinned by the geometry test in
# tests/sim/terrain_adaptation_test.cc; hole-8cm-under-leg-genghis2.yaml is what it reaches).
# What it does: the leg searches, finds the rim's wall, and the robot stays up.
name: hole-under-leg-genghis2
robot: genghis2
duration: 15
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: hole, center: [0.15, 0.15], size: [0.10, 0.10], depth: 0.13}
goal: none
# the criteria of its ctest case (tests/sim/terrain_adaptation_test.cc): the leg searches, the
# robot stays up
expect:
  fell: false
  foothold_searches.1: {at_least: 1}
  clearance_at_end: {above: 0.02}
