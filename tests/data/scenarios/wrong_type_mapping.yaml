# field: terrain
# message: expected a mapping
name: bad
duration_s: 5
terrain: flat
