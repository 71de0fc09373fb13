# One leg (leg 1, front left) over an 8 cm deep hole: about the deepest this model of Genghis II
# can reach with its belly clear of the rim (10 cm legs from mounts 2 cm above the belly).
name: hole-8cm-under-leg-genghis2
robot: genghis2
duration: 15
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: hole, center: [0.15, 0.15], size: [0.10, 0.10], depth: 0.08}
goal: none
