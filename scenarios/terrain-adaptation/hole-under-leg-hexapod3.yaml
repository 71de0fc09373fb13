# One leg (leg 1, front left) over a hole more than 12 cm deep: the paper's robot accommodated
# a depth of more than 12 cm.
name: hole-under-leg-hexapod3
robot: hexapod3
duration: 15
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: hole, center: [0.226, 0.166], size: [0.10, 0.10], depth: 0.13}
goal: none
# the criteria of its ctest case (tests/sim/terrain_adaptation_test.cc, ExpectSettledOnAllFeet)
expect:
  fell: false
  settled_time: {below: 15}
  feet_down_at_end: {equals: legs}
  clearance_at_end: {above: 0.02}
  min_stability_margin: {above: 0.05}
