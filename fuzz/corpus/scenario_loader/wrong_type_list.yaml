# field: disturbances[0].force_N
# message: expected a list of 3 numbers
name: bad
duration_s: 5
disturbances:
  - {t_s: 1.0, type: push, force_N: [0, 900], duration_s: 0.1}
