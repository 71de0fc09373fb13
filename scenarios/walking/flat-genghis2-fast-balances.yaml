# Smooth ground, the whole controller, full speed ahead, with the balances allowed to move the
# feet three times faster than by default (0.15 m/s instead of 0.05): the body keeps up with
# the steps, and the foot switches' gain over load sensing shows (the paper's "at least three
# times faster"). Compare with flat-genghis2.yaml, the same run at the default limit. The steps
# descend at the paper's pace (0.05 m/s between load readings, not terrapod's faster 0.065):
# the paper's prediction is for its own slow descent. For the same reason its movement level
# waits, as the paper's did, while a supporting leg's load cannot be read (latch_support: false):
# with terrapod's latch the load-sensing robot walks 1.72 cm/s here instead of 1.66. Its steps
# are lifted and carried at the controller's 0.25 m/s, not genghis2's own walking default, its
# balances read the paper's sums, and a leg waiting to step is lowered by the paper's ground
# accommodation, and its stroke is the 3.86 cm genghis2-contacts walks with (the controller's
# default kept within its reach), not genghis2's walking defaults (yaw per step group, held
# waiting legs, a 5.5 cm stroke).
name: flat-genghis2-fast-balances
robot: genghis2
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
posture_level: {max_foot_speed: 0.15, yaw_per_step_group: false}
terrain_level: {paused_step_descent_speed: 0.05, paused_step_descent_high_factor: 1}
movement: {latch_support: false, hold_waiting_legs: false, step_speed: 0.25, stroke: 0.0386}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
