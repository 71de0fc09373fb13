# A curve on smooth ground for eq. 9, eight legs: speed 0.7 and turn 0.3 give the right legs the
# full stroke and the left legs 0.4 of it, so the body follows a circle to the left of radius
# rho = Ly (Sr + Sl) / (Sr - Sl).
name: turn-radius-octopod3
robot: octopod3
duration: 40
levels: {posture: true, terrain: true, movement: true, drive: false}
commands:
  - {t: 0, speed: 0.7, turn: 0.3}
goal: none
