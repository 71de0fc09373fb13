# As uneven-genghis2.yaml, with a contact switch in each foot: ground accommodation no longer
# waits for still joints to read the load, so the feet settle sooner.
name: uneven-genghis2-contacts
robot: genghis2-contacts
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
