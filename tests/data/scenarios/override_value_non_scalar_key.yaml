# field: controller_overrides.mpc.weights
# message: mpc.weights.[1]: expected a name as the key (theta, p, omega or v), got a list
name: bad
duration_s: 1
controller_overrides:
  mpc: {weights: "{[1]: 2}"}
