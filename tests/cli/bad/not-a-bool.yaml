name: bad
robot: genghis2
duration: 5
levels: {posture: true, terrain: true, movement: true}
posture_level:
  yaw_per_step_group: sometimes
