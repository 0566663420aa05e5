# field: initial
# message: expected lying or standing
name: bad
duration_s: 5
initial: sitting
