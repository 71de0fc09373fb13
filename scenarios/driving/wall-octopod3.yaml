# A wall ahead, eight legs, the whole controller with the driving module: the whiskers touch the
# wall, the robot slows, backs off and turns away.
name: wall-octopod3
robot: octopod3
duration: 60
levels: {posture: true, terrain: true, movement: true, drive: true}
terrain:
  - {type: wall, x: 0.40, height: 0.15}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
