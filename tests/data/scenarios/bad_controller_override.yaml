# field: controller_overrides.standup.kp
# message: unknown controller setting
name: bad
duration_s: 1
controller_overrides:
  standup: {kp: 300}
