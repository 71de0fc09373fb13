# Smooth ground, full speed ahead, from an arbitrary token distribution of zero winding: legs 2
# and 5 hold both their tokens (not a tripod). The paper expects the tripod gait to emerge.
name: zero-winding-start-hexapod3
robot: hexapod3
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
movement:
  # the holder of each token round the ring: 1-3, 3-5, 5-6, 6-4, 4-2, 2-1
  start_token_holders: [3, 5, 5, 6, 2, 2]
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
