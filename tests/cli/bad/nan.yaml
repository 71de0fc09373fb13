name: bad
robot: genghis2
duration: .nan
