# field:
# message: malformed YAML
name: bad
duration_s: 5
commands:
  - {t_s: 0.0, gait: stand
  - {t_s: 1.0}
