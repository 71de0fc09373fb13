# One leg (leg 1) over a hole too deep to reach: the foothold search must find ground beside
# it, or report failure, and the robot must stay up.
name: deep-hole-hexapod3
robot: hexapod3
duration: 20
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: hole, center: [0.226, 0.166], size: [0.10, 0.10], depth: 0.5}
goal: none
# the criteria of its ctest case (tests/sim/terrain_adaptation_test.cc): the leg searches, the
# robot stays up
expect:
  fell: false
  foothold_searches.1: {at_least: 1}
  clearance_at_end: {above: 0.02}
