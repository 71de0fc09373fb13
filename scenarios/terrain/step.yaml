# A 3 cm step up between the front and the middle feet: the front pair stands higher.
name: terrain-step
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain:
  - {type: step, x: 0.075, height: 0.03}
goal: none
