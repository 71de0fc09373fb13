# A 10 cm wall just in front of the body (its front is at x 0.20).
name: terrain-wall
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain:
  - {type: wall, x: 0.30, height: 0.10}
goal: none
