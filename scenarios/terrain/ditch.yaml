# A 10 cm wide, 10 cm deep ditch just in front of the body (its front is at x 0.20).
name: terrain-ditch
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain:
  - {type: ditch, x: 0.25, width: 0.10, depth: 0.10}
goal: none
