# field: expect.windows[0].vz_mps
# message: unknown key
name: bad
duration_s: 5
expect:
  no_fall: true
  windows:
    - {from_s: 1, to_s: 2, vz_mps: [0, 1]}
