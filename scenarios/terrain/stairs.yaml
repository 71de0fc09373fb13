# Five 3 cm steps up, 15 cm deep, just in front of the body (its front is at x 0.20).
name: terrain-stairs
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain:
  - {type: stairs, x: 0.25, count: 5, rise: 0.03, run: 0.15}
goal: none
