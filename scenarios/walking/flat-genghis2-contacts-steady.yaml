# flat-genghis2-contacts with the yaw balance read per step group and the balances solved
# together (posture_level.coupled): the tripods step as groups, the body neither yaws nor pitches
# back and forth, and no foot beside a stepping one leaves the ground (docs/scenarios.md,
# posture_level; docs/walking-experiments.md, "Twentieth session"). Not the defaults: on steps
# the coupled solve is worse. Since the twenty-second session genghis2-contacts' robot file reads
# the yaw per step group by default (and walks without a Rule 1 tick here even without the
# coupled solve); the key keeps this case so if that changes.
name: flat-genghis2-contacts-steady
robot: genghis2-contacts
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
posture_level: {coupled: true, yaw_per_step_group: true}
expect:
  fell: false
  rule1_violations: {equals: 0}
  mean_speed: {above: 0.04}
