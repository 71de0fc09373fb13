# Standing across a 15 degree slope (uphill ahead), slope adaptation off: with it, the body
# shifts uphill and the least stability margin grows.
name: slope15-off-genghis2
robot: genghis2
duration: 15
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain_level: {slope_adaptation: false}
terrain:
  - {type: slope, x: -1.0, length: 2.0, angle_deg: 15}
goal: none
