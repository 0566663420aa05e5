# field: expect.windows[0].z_m
# message: expected [min, max] with min <= max
name: bad
duration_s: 5
expect:
  windows:
    - {from_s: 1, to_s: 2, z_m: [0.5, 0.4]}
