# A cliff ahead, eight legs, the drive level on: the range sensors see the drop, the robot walks
# back, turns away (155 degrees by odometry) and walks on, never falling off the edge.
name: cliff-octopod3
robot: octopod3
duration: 90
levels: {posture: true, terrain: true, movement: true, drive: true}
terrain:
  - {type: cliff, x: 0.35}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
