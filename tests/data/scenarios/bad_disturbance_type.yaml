# field: disturbances[0].type
# message: unknown disturbance type 'kick'; expected: push
name: bad
duration_s: 5
disturbances:
  - {t_s: 1.0, type: kick, force_N: [0, 100, 0], duration_s: 0.1}
