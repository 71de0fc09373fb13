# Standing across a 15 degree slope (uphill ahead), slope adaptation on: with it, the body
# shifts uphill and the least stability margin grows.
name: slope15-on-hexapod3
robot: hexapod3
duration: 15
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain_level: {slope_adaptation: true}
terrain:
  - {type: slope, x: -1.0, length: 2.0, angle_deg: 15}
goal: none
