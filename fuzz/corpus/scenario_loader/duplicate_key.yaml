# field: commands[0].vx_mps
# message: duplicate key
name: bad
duration_s: 5
commands:
  - {t_s: 0.0, vx_mps: 0.5, vx_mps: 1.0}
