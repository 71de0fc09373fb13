# Uneven ground under the whole robot: 5 cm cells within +-1 cm.
name: terrain-rough
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain:
  - {type: rough, x: [-0.30, 0.30], amplitude: 0.01, cell: 0.05}
goal: none
