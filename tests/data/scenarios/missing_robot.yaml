# field: robot
# message: no robot file
name: bad
robot: cheetah4
duration_s: 5
