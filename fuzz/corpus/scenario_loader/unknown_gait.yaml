# field: commands[2].gait
# message: unknown gait 'trott'; expected one of: stand, trot, flying_trot
name: bad
duration_s: 5
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 2.0, vx_mps: 0.0}
  - {t_s: 3.0, gait: trott}
