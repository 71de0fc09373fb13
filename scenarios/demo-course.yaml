# The default course of `terrapod run`, `view` and `record`, and of `make demo`: Genghis II
# released over mixed difficult terrain (a rough patch under its feet, a step, a box and a ditch
# ahead). Posture control, terrain adaptation and movement generation run (the drive level is
# not built yet): the robot lands, fits its feet to the rough ground and walks ahead over it in
# a free gait; at today's walking speed it has not reached the step when the run ends.
name: demo-course
robot: genghis2
duration: 20
seed: 7
start: {x: 0, y: 0, yaw_deg: 0}
levels: {posture: true, terrain: true, movement: true, drive: false}
terrain:
  - {type: rough, x: [-0.4, 0.5], y: [-0.5, 0.5], amplitude: 0.01, cell: 0.05}
  - {type: step, x: 0.8, height: 0.06}
  - {type: box, center: [1.3, 0.1], size: [0.2, 0.2], height: 0.07}
  - {type: ditch, x: 1.7, width: 0.15, depth: 0.05}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 2.2}
