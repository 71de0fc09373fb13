# Smooth ground, full speed ahead, with the step sequence imposed by a higher level instead of
# Rule 2: the classic wave gait, rear to front on the right side, then on the left (legs 6, 4,
# 2, then 5, 3, 1), which no token distribution gives (a ring passes a step only to a ring
# neighbour, and 2 and 5 are not neighbours). Rule 1 still holds: each leg waits for its
# neighbours to be down.
name: step-order-hexapod3
robot: hexapod3
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
movement:
  step_order: [6, 4, 2, 5, 3, 1]
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
