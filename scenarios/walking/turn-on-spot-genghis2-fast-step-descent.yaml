# turn-on-spot-genghis2 with its steps coming down twice as fast while well above the foothold
# they left (terrain_level.paused_step_descent_high_factor) and a leg that waits only for its
# neighbours' landings held on the ground meanwhile (movement.hold_waiting_legs): without the
# hold, the fast descent lets a waiting leg be lowered, which tips the foot beside a stepping
# leg off the ground (docs/walking-experiments.md, "Twenty-first session").
name: turn-on-spot-genghis2-fast-step-descent
robot: genghis2
duration: 30
levels: {posture: true, terrain: true, movement: true}
commands:
  - {t: 0, speed: 0, turn: 1}
goal: none
terrain_level: {paused_step_descent_high_factor: 2}
movement: {hold_waiting_legs: true}
expect:
  fell: false
  mean_yaw_rate_deg_s: {at_least: 9}
  displacement.x: {above: -0.05, below: 0.05}
  displacement.y: {above: -0.05, below: 0.05}
  rule1_violations: {equals: 0}
