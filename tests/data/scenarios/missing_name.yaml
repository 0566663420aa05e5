# field: name
# message: missing; expected a string
duration_s: 5
