# The paper's Table 1 as printed (Kim, Oh, Tsourdos): N = 4, the paper's gradient solver with the
# Euler prediction of eq. 4, soft penalties only (the aircraft does NOT enforce its limits, so
# commands may leave |u_v - v0| <= vmax, |u_omega| <= wmax; summary.json reports how often in
# limit_violation_frac). Every key not named here keeps the default of config/default.yaml.
name: paper
tracking:
  model: singer  # the paper's EKF on the Singer model, whatever the default
uav:
  hard_limits: false
nmpc:
  horizon: 4
  solver: paper
  prediction: euler
  phase_term: paper  # eq. 29 as printed (the inner product of the two range vectors)
  orbit_restart: false  # the paper warm-starts only
  terminal_cost: none  # the paper's terminal terms only
  pr: 2e5           # Table 1
  qr: -1            # pr/N
  qd: -1            # pd/N
  max_iterations: 100
  initial_step: 0.3
  step_shrink: 0.8
lvfg:
  heading_for_speed: false  # eq. 64 solved for vd, as printed
