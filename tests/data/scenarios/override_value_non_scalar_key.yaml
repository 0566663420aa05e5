# field: controller_overrides.mpc.weights
# message: field `mpc.weights.[1]`: expected a name as the key (one of: theta, p, omega, v), got a list
name: bad
duration_s: 1
controller_overrides:
  mpc: {weights: "{[1]: 2}"}
