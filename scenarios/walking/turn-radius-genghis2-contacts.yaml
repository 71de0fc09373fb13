# A curve on smooth ground for eq. 9: speed 0.7 and turn 0.3 give the right legs the full
# stroke and the left legs 0.4 of it, so the body follows a circle to the left of radius
# rho = Ly (Sr + Sl) / (Sr - Sl).
name: turn-radius-genghis2-contacts
robot: genghis2-contacts
duration: 40
levels: {posture: true, terrain: true, movement: true, drive: false}
commands:
  - {t: 0, speed: 0.7, turn: 0.3}
goal: none
