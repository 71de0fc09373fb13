# The default course of `terrapod run`: Genghis II released over mixed difficult terrain (a
# rough patch under its feet, a step, a box and a ditch ahead). Until the movement and drive
# levels exist, posture control and terrain adaptation run: the robot lands, fits its feet to
# the ground and holds its posture.
name: demo-course
robot: genghis2
duration: 10
seed: 7
start: {x: 0, y: 0, yaw_deg: 0}
levels: {posture: true, terrain: true, movement: false, drive: false}
terrain:
  - {type: rough, x: [-0.4, 0.5], y: [-0.5, 0.5], amplitude: 0.01, cell: 0.05}
  - {type: step, x: 0.8, height: 0.06}
  - {type: box, center: [1.3, 0.1], size: [0.2, 0.2], height: 0.07}
  - {type: ditch, x: 1.7, width: 0.15, depth: 0.05}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 2.2}
