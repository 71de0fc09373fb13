# As uneven-genghis2.yaml, with a contact switch in each foot: ground accommodation no longer
# waits for still joints to read the load, so the feet settle sooner.
name: uneven-genghis2-contacts
robot: genghis2-contacts
duration: 15
seed: 3
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: rough, x: [-0.45, 0.45], y: [-0.45, 0.45], amplitude: 0.03, cell: 0.08}
goal: none
