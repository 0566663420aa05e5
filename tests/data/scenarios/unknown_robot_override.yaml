# field: robot_overrides.payload
# message: unknown key
name: bad
duration_s: 5
robot_overrides: {payload: 3}
