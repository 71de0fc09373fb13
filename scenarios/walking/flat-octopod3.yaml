# Smooth ground, the whole controller, full speed ahead: the eight-legged robot. Rule 1 as is on
# its ring of eight gives two alternating groups of four (every other leg round the ring).
name: flat-octopod3
robot: octopod3
duration: 30
levels: {posture: true, terrain: true, movement: true, drive: false}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
