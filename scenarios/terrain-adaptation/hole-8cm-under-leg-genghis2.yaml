# One leg (leg 1, front left) over an 8 cm deep hole: about the deepest this model of Genghis II
# can reach with its belly clear of the rim (10 cm legs from mounts 2 cm above the belly).
name: hole-8cm-under-leg-genghis2
robot: genghis2
duration: 15
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: hole, center: [0.15, 0.15], size: [0.10, 0.10], depth: 0.08}
goal: none
# the criteria of its ctest case (tests/sim/terrain_adaptation_test.cc, ExpectSettledOnAllFeet)
expect:
  fell: false
  settled_time: {below: 15}
  feet_down_at_end: {equals: legs}
  clearance_at_end: {above: 0.02}
  min_stability_margin: {above: 0.05}
