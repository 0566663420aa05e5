# field: robot
# message: no robot file
name: bad
robot: ../robots/nowhere.yaml
duration_s: 5
