# A tiny course for the bench test: rough ground drawn from the seed.
name: mini-rough-hexapod3
robot: hexapod3
difficulty: 3
duration: 6
seed: 4
levels: {posture: true, terrain: true, movement: true, drive: false}
terrain:
  - {type: rough, x: [0.2, 1.0], amplitude: 0.02, cell: 0.05}
commands:
  - {t: 0, speed: 1, turn: 0}
goal: {x: 0.3}
