# A scenario that does not load (an unknown key): terrapod bench must refuse the course.
name: bench-bad
robot: genghis2
gravity: 9.81
