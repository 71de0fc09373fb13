# A tiny course for the bench test: a step up in front of the robot.
name: mini-step-hexapod3
robot: hexapod3
difficulty: 2
duration: 6
levels: {posture: true, terrain: true, movement: true, drive: false}
terrain:
  - {type: step, x: 0.35, height: 0.04}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 0.3}
