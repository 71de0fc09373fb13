# flat-genghis2 with the yaw balance read per step group (posture_level.yaw_per_step_group): the
# tripods, two feet on one side and one on the other, no longer yaw the body back and forth, and
# every leg strokes alike (the paper's sums: the middle legs twice as far as the others).
# docs/walking-experiments.md, "Twentieth session". Since the twenty-first session genghis2's
# robot file turns it on by default; the key here keeps this case so if that default changes.
name: flat-genghis2-yaw-per-step-group
robot: genghis2
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
posture_level: {yaw_per_step_group: true}
