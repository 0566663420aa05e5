# field: controller_overrides.standup.kp
# message: unknown key; expected one of: duration_s, kp_Nm_per_rad, kd_Nms_per_rad, weight_feedforward
name: bad
duration_s: 1
controller_overrides:
  standup: {kp: 300}
