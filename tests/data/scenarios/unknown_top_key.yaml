# field: durations_s
# message: unknown key
name: bad
durations_s: 5
