# field: disturbances[0].force
# message: unknown key
name: bad
duration_s: 5
disturbances:
  - {t_s: 1.0, type: push, force: [0, 100, 0], duration_s: 0.1}
