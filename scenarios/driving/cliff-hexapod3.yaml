# A cliff ahead: the front legs' foothold searches fail, the robot walks back, turns away
# (155 degrees by odometry, beyond the paper's 90) and walks on, never falling off the edge.
name: cliff-hexapod3
robot: hexapod3
duration: 90
levels: {posture: true, terrain: true, movement: true, drive: true}
terrain:
  - {type: cliff, x: 0.35}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
