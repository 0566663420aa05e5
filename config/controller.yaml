# Controller parameters: ONE set for every gait (the paper's claim, Sec. V). Units in the names.
# Scenario files may override any key under controller_overrides (dotted path, e.g. mpc.alpha).
mpc:
  # Table I of the paper: the MPC's simplified single-rigid-body model.
  mass_kg: 43.0
  inertia_body_kgm2: [0.41, 2.1, 2.1]     # Ixx, Iyy, Izz about the COM, body frame
  gravity_mps2: 9.8                         # |g_z|
  mu: 0.6                                   # friction coefficient of the square pyramid (eqs. 23-24)
  f_min_N: 10.0                             # normal force bounds of a stance foot (eq. 22)
  f_max_N: 666.0
  alpha: 1.0e-6                             # force weight, K = alpha * I (eq. 28)
  # Diagonal state weights L (eq. 28), state order [Theta, p, omega, v] (the gravity state is
  # not weighted). Table I gives Theta 1, z 50, yaw rate 1, v 1; the paper leaves x, y and the
  # roll/pitch rates unspecified: x-y position is weighted lightly so drift is corrected without
  # fighting the velocity command.
  weights:
    theta: [1.0, 1.0, 1.0]
    p: [0.0, 0.0, 50.0]
    omega: [0.0, 0.0, 1.0]
    v: [1.0, 1.0, 1.0]
  horizon: 10                               # steps; one gait cycle (10 to 16, Sec. V-A)
  dt_s: 0.03                                # MPC time step; the horizon spans horizon * dt_s
  qp_max_iterations: 500
