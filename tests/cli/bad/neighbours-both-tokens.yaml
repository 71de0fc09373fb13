# Legs 1 and 3 are ring neighbours (ring 1-3-5-6-4-2): they cannot both start holding both
# their tokens.
name: neighbours-both-tokens
robot: hexapod3
levels: {posture: true, terrain: true, movement: true}
movement:
  start_both_tokens: [1, 3, 6]
