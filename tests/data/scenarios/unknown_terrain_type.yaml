# field: terrain.features[1].type
# message: unknown terrain type 'stairz'; expected one of: slope, stairs, debris, rough
name: bad
duration_s: 5
terrain:
  friction: 0.6
  features:
    - {type: slope, angle_deg: 10, start_x_m: 2.0, length_m: 4.0}
    - {type: stairz, steps: 4, rise_m: 0.17, run_m: 0.30, start_x_m: 1.5}
