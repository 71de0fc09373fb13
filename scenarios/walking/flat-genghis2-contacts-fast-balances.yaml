# Smooth ground, the whole controller, full speed ahead, with the balances allowed to move the
# feet three times faster than by default (0.15 m/s instead of 0.05): the body keeps up with
# the steps, and the foot switches' gain over load sensing shows (the paper's "at least three
# times faster"). It walks as flat-genghis2-fast-balances.yaml does, the pair differing only in
# the foot switches: the paper's yaw sums, the controller's step speed and its stroke kept within
# the feet's reach (3.86 cm), not genghis2-contacts' walking defaults.
name: flat-genghis2-contacts-fast-balances
robot: genghis2-contacts
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
posture_level: {max_foot_speed: 0.15, yaw_per_step_group: false}
movement: {step_speed: 0.25, stroke: 0.0386}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
