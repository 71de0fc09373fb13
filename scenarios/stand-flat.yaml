# Genghis II released on flat ground and left standing: the posture level alone.
name: stand-flat
robot: genghis2
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain: []
goal: none
