name: bad
robot: genghis2
duration: 5
levels: {posture: true, terrain: true, movement: true}
movement:
  yaw_per_step_group: sometimes
