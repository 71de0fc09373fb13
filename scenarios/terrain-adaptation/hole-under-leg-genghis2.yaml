# One leg (leg 1, front left) over a hole more than 12 cm deep: the paper's robot accommodated
# a depth of more than 12 cm. This model of Genghis II does not yet: with its legs 10 cm long
# from mounts 2 cm above the belly, the foot cannot reach 13 cm below the rim unless the body
# tips into the hole (see hole-8cm-under-leg-genghis2.yaml for what it does reach).
name: hole-under-leg-genghis2
robot: genghis2
duration: 15
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: hole, center: [0.15, 0.15], size: [0.10, 0.10], depth: 0.13}
goal: none
