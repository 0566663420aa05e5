# field: duration_s
# message: expected a number > 0, got -1
name: bad
duration_s: -1
