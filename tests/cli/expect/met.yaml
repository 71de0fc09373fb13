# genghis2 released on flat ground: it lands and settles at once, which this file expects.
name: expect-met
robot: genghis2
duration: 3
expect:
  fell: false
  settled_time: {below: 2}
  feet_down_at_end: {equals: legs}
