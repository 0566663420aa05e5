# field: terrain.features[0].steps
# message: expected an integer >= 1
name: bad
duration_s: 5
terrain:
  features:
    - {type: stairs, steps: 0, rise_m: 0.17, run_m: 0.30, start_x_m: 1.5}
