# Smooth ground, full speed ahead, from a token distribution of winding +4 (= n - 2): only leg 2
# holds both its tokens, so a single step runs round the ring 1-3-5-6-4-2 backwards
# (2, 4, 6, 5, 3, 1) instead of the tripod gait of the default start.
name: wave-start-hexapod3
robot: hexapod3
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
movement:
  # the holder of each token round the ring: 1-3, 3-5, 5-6, 6-4, 4-2, 2-1
  start_token_holders: [3, 5, 6, 4, 2, 2]
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
