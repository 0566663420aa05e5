# field: commands[1]
# message: expected a mapping (key: value), got '5'
name: bad
duration_s: 5
commands:
  - {t_s: 0.0, gait: stand}
  - 5
