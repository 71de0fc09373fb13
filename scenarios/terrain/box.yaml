# A 3 cm block under the front left foot (leg 1, at x 0.15, y 0.15).
name: terrain-box
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain:
  - {type: box, center: [0.15, 0.15], size: [0.10, 0.10], height: 0.03}
goal: none
