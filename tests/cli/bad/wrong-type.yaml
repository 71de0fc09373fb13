name: bad
robot: genghis2
duration: long
