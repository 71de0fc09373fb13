# One leg (leg 1, front left) over a step 13 cm high, the others on flat ground: the paper's
# Genghis II accommodated with every foot in contact on a step of more than 12 cm. genghis2
# cannot: with the box 2.5 cm beside its body no posture has that foot on the box top and the
# others on the floor (a straight 2-joint leg clears the box's near edge only with its mount
# about as high as the top; docs/walking-experiments.md, "Ninth session"). The legs that cannot
# reach the floor search, and the robot stays up on its legs.
name: step-under-leg-genghis2
robot: genghis2
duration: 15
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: box, center: [0.15, 0.15], size: [0.10, 0.10], height: 0.13}
goal: none
# the criteria of its ctest case (tests/sim/terrain_adaptation_test.cc,
# TerrainAdaptationGenghis2.OnAThirteenCentimetreStepUnderOneLegItSearchesAndStaysUp) but the
# search, which that test counts over the legs other than leg 1
expect:
  fell: false
  clearance_at_end: {above: 0.02}
