# The robot stands on a 10 degree ramp that runs from x -0.3 to 0.7.
name: terrain-slope
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain:
  - {type: slope, x: -0.30, length: 1.0, angle_deg: 10}
goal: none
