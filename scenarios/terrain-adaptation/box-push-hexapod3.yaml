# A leg pushed horizontally into a box skips over it: leg 1 (front left) is moved 6 cm forward
# at t = 3 s, into a 4 cm high box 1.5 cm ahead of its foot.
name: box-push-hexapod3
robot: hexapod3
duration: 12
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: box, center: [0.25, 0.166], size: [0.02, 0.12], height: 0.04}
leg_moves:
  - {t: 3, leg: 1, dx: 0.06}
goal: none
# the criteria of its ctest case (tests/sim/terrain_adaptation_test.cc, BoxPush) but where the
# foot ends, which is not a result measure
expect:
  fell: false
  skips.1: {at_least: 1}
  clearance_at_end: {above: 0.02}
