# Soft ground under the whole robot, giving way up to 1 cm under load.
name: terrain-soft
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain:
  - {type: soft, center: [0.0, 0.0], size: [0.60, 0.50], sink: 0.01}
goal: none
