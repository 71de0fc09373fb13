# The box of box-push-genghis2.yaml 6 mm farther: the foot meets it 1.6 cm into its 4.6 cm move,
# with less of the move left to lag by. Pushing against it, the leg's servos saturate and the
# whole robot slides back a little, so the foot lags its command by at most about 11 mm: the
# collision must be read from less than that.
name: box-push-far-genghis2
robot: genghis2
duration: 12
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: box, center: [0.178, 0.15], size: [0.012, 0.12], height: 0.04}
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
