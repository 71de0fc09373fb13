# The paper's first terrain-level test: released on uneven ground with only posture control
# and terrain adaptation, the robot reaches a stable posture with every foot on the ground.
name: uneven-hexapod3
robot: hexapod3
duration: 15
seed: 3
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: rough, x: [-0.45, 0.45], y: [-0.45, 0.45], amplitude: 0.03, cell: 0.08}
goal: none
# the criteria of its ctest case (tests/sim/terrain_adaptation_test.cc, ExpectSettledOnAllFeet)
expect:
  fell: false
  settled_time: {below: 5}
  feet_down_at_end: {equals: legs}
  clearance_at_end: {above: 0.02}
  min_stability_margin: {above: 0.05}
