# field: expect.no_fall
# message: expected true or false
name: bad
duration_s: 5
expect: {no_fall: maybe}
