name: bad
robot: no-such-robot
