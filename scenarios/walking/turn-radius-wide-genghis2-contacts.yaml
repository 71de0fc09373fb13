# A wider curve on smooth ground for eq. 9: speed 0.8 and turn 0.2 give the right legs the full
# stroke and the left legs 0.6 of it, so the body follows a circle to the left of radius
# rho = Ly (Sr + Sl) / (Sr - Sl), about twice that of turn-radius-genghis2-contacts.
name: turn-radius-wide-genghis2-contacts
robot: genghis2-contacts
duration: 60
levels: {posture: true, terrain: true, movement: true, drive: false}
commands:
  - {t: 0, speed: 0.8, turn: 0.2}
goal: none
