# A block under the middle of the body, taller than the body's clearance: the belly lands on it.
# Obstacle avoidance off: with it, the contact raises the body for a while.
name: belly-box-off-hexapod3
robot: hexapod3
duration: 8
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain_level: {obstacle_avoidance: false}
terrain:
  - {type: box, center: [0.0, 0.0], size: [0.08, 0.08], height: 0.10}
goal: none
# the criterion of its ctest case (tests/sim/terrain_adaptation_test.cc): the belly rests on the
# block
expect:
  clearance_at_end: {below: 0.0005}
