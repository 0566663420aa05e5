# field: duration_s
# message: expected a number in (0, 3600] (s), got -1
name: bad
duration_s: -1
