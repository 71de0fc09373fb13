# Smooth ground with 5% of contact detections missed: the gait resynchronises into a tripod.
name: missed-contacts-genghis2
robot: genghis2
duration: 30
levels: {posture: true, terrain: true, movement: true}
faults: {missed_contact_rate: 0.05}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
