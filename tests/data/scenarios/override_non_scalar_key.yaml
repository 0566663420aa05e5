# field: controller_overrides.[1]
# message: expected a name as the key (a setting name, e.g. mpc.alpha), got a list
name: bad
duration_s: 1
controller_overrides: {[1]: 2}
