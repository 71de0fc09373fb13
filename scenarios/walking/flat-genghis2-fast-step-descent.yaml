# flat-genghis2 with its steps coming down twice as fast while the foot is well above the
# foothold it left (terrain_level.paused_step_descent_high_factor): fewer of the pauses its load
# readings need, so it walks faster (docs/scenarios.md, terrain_level; docs/walking-experiments.md,
# "Twenty-first session"). Not the default: turning on the spot it loses Rule 1 by the ground
# truth from some starts.
name: flat-genghis2-fast-step-descent
robot: genghis2
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
terrain_level: {paused_step_descent_high_factor: 2}
expect:
  fell: false
  rule1_violations: {equals: 0}
  mean_speed: {above: 0.031}
