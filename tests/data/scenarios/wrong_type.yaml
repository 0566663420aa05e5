# field: duration_s
# message: expected a number, got 'five'
name: bad
duration_s: five
