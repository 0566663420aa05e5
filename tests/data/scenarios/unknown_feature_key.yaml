# field: terrain.features[0].angle
# message: unknown key
name: bad
duration_s: 5
terrain:
  features:
    - {type: slope, angle: 10, start_x_m: 2.0, length_m: 4.0}
