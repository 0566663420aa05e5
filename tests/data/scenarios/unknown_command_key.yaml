# field: commands[1].vx
# message: unknown key; expected one of: t_s, gait, vx_mps
name: bad
duration_s: 5
commands:
  - {t_s: 0.0, gait: stand}
  - {t_s: 1.0, vx: 1.0}
