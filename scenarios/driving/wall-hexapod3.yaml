# A wall ahead, the whole controller with the driving module: the whiskers touch the wall, the
# robot slows, backs off and turns away (the paper's driving module).
name: wall-hexapod3
robot: hexapod3
duration: 60
levels: {posture: true, terrain: true, movement: true, drive: true}
terrain:
  - {type: wall, x: 0.40, height: 0.15}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
