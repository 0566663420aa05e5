# field: commands[1].t_s
# message: expected commands in time order
name: bad
duration_s: 5
commands:
  - {t_s: 2.0, gait: stand}
  - {t_s: 1.0, gait: trot}
