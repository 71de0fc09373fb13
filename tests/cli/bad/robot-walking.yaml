# The robot file's walking stroke is out of range (tests/cli/robots/bad-walking.yaml).
name: robot-walking
robot: ../robots/bad-walking.yaml
duration: 1
commands:
  - {t: 0, speed: 1, turn: 0}
goal: none
