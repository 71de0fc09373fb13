# The 3-joint hexapod released on flat ground and left standing: the posture level alone.
name: stand-flat-hexapod3
robot: hexapod3
duration: 5
levels: {posture: true, terrain: false, movement: false, drive: false}
terrain: []
goal: none
