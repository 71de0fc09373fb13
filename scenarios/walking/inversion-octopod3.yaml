# A sudden forward-to-backward command at t = 12 s (the paper's Figure 6) with eight legs: every
# token is exchanged, the legs that had begun a step undo it, and the robot walks back.
name: inversion-octopod3
robot: octopod3
duration: 30
levels: {posture: true, terrain: true, movement: true}
commands:
  - {t: 0, speed: 1, turn: 0}
  - {t: 12, speed: -1, turn: 0}
goal: none
