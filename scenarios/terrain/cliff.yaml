# The ground ends just in front of the body (its front is at x 0.20).
name: terrain-cliff
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain:
  - {type: cliff, x: 0.30}
goal: none
