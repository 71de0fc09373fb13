# Smooth ground, the whole controller, full speed ahead, on four legs: the stricter rule (one
# leg at a time, the body shifted over the other three feet first).
name: flat-quadruped3
robot: quadruped3
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
