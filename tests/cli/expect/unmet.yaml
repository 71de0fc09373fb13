# The same release, expected to have settled before it could (it needs a second on all feet).
name: expect-unmet
robot: genghis2
duration: 3
expect:
  fell: false
  settled_time: {below: 0.5}
