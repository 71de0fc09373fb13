# One leg (leg 1, front left) over a step more than 12 cm high, the others on flat ground: the
# robot must accommodate with every foot in contact, the body stable (the paper: > 12 cm).
name: step-under-leg-genghis2
robot: genghis2
duration: 15
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: box, center: [0.15, 0.15], size: [0.10, 0.10], height: 0.13}
goal: none
# the criteria of its ctest case (tests/sim/terrain_adaptation_test.cc, ExpectSettledOnAllFeet)
expect:
  fell: false
  settled_time: {below: 15}
  feet_down_at_end: {equals: legs}
  clearance_at_end: {above: 0.02}
  min_stability_margin: {above: 0.05}
