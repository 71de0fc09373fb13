# A leg pushed horizontally into a box skips over it: leg 1 (front left) is moved 3.5 cm
# forward at t = 3 s, into a 4 cm high, 1.2 cm thick box 1 cm ahead of its foot. Leg collision avoidance backs
# off, lifts and reissues the move until the foot is past the box, then lets it down. The 3.5 cm
# are where the foot comes down; lifted 2.5 cm, the 2-joint foot swings on a wider arc and
# travels 4.6 cm. (Until the moves were measured so, this asked for 4.5 cm, which the foot then
# covered in the air and came down 3.5 cm ahead.)
name: box-push-genghis2
robot: genghis2
duration: 12
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: box, center: [0.172, 0.15], size: [0.012, 0.12], height: 0.04}
leg_moves:
  - {t: 3, leg: 1, dx: 0.035}
goal: none
physics: {terrain_resolution: 0.005}   # resolve the thin box
# the criteria of its ctest case (tests/sim/terrain_adaptation_test.cc, BoxPush) but where the
# foot ends, which is not a result measure
expect:
  fell: false
  skips.1: {at_least: 1}
  clearance_at_end: {above: 0.02}
