# Flat ground, written as a feature.
name: terrain-flat
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain:
  - {type: flat}
goal: none
