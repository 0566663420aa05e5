# field: commands
# message: expected a list
name: bad
duration_s: 5
commands: {t_s: 0.0, gait: stand}
