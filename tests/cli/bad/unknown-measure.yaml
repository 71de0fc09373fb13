# An expectation on a measure the result does not have (settled_time misspelt).
name: unknown-measure
robot: genghis2
duration: 1
expect:
  setled_time: {below: 5}
