name: bad
duration_s: 1
controller_overrides: {[1]: 2}
terrain:
  {a: 1}: flat
