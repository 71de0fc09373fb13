# A block under the middle of the body, taller than the body's clearance: the belly lands on it.
# Obstacle avoidance on: with it, the contact raises the body for a while.
name: belly-box-on-hexapod3
robot: hexapod3
duration: 8
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain_level: {obstacle_avoidance: true}
terrain:
  - {type: box, center: [0.0, 0.0], size: [0.08, 0.08], height: 0.10}
goal: none
# the criteria of its ctest case (tests/sim/terrain_adaptation_test.cc): settled, the belly off
# the block
expect:
  fell: false
  settled_time: {at_least: 0}
  clearance_at_end: {above: 0.0015}
