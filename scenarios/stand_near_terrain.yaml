name: stand_near_terrain
description: Stands up in front of stairs (4 x 0.15 m, landing, descent), fixed debris and a rough patch, and holds; the terrain is probed by the unit tests
robot: cheetah3
duration_s: 4
seed: 2
initial: lying
terrain:
  friction: 0.7
  features:
    - {type: stairs, steps: 4, rise_m: 0.15, run_m: 0.30, start_x_m: 1.2, width_m: 1.5, descend: true, landing_m: 0.6}
    - {type: rough, amplitude_m: 0.03, region_m: [-3.0, -1.0, -1.0, 1.0], seed: 4}
    - {type: debris, count: 12, size_m: [0.03, 0.08], region_m: [4.5, 5.5, -0.6, 0.6], seed: 3}
    - {type: debris, count: 5, size_m: [0.03, 0.06], region_m: [-0.8, -0.6, 1.0, 1.5], seed: 5, loose: true}
commands:
  - {t_s: 0.0, gait: stand}
expect:
  no_fall: true
  windows:
    - {from_s: 2.0, to_s: 4.0, z_m: [0.43, 0.47], height_m: [0.43, 0.47], max_abs_roll_deg: 2, max_abs_pitch_deg: 2}
