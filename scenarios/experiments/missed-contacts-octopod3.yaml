# Smooth ground with 5% of contact detections missed, eight legs: the two groups of four resynchronise.
name: missed-contacts-octopod3
robot: octopod3
duration: 30
levels: {posture: true, terrain: true, movement: true}
faults: {missed_contact_rate: 0.05}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
