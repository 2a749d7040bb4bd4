name: "default"
control:
  Ts: 0.5  # control and radar period, s
  sumo_step_s: 0.1  # SUMO step, s
  warmup_s: 60  # metrics start at t >= warmup_s
tracking:
  model: road  # singer: the paper's EKF on the Singer model; road: road-constrained IMM on the network's lanes (needs a network; singer without one)
  prediction: "road"  # the road tracker's prediction of the car (guidance, prediction metrics): road: along the lanes through junctions; singer: the Singer model from the road-constrained estimate
  fold_back_m: 15  # a road hypothesis put this far before its lane's start goes back onto the lane it came from, m (0: never)
  route_turns: 0.8  # the weight of the network's fastest routes in the prior of which way a car leaves a junction (0: by the heading change alone)
  route_history: true  # the fastest routes' turn shares also depend on the road the car came from
  exit_free_flow: 0.6  # the least free-flow (speeding up) probability of a car leaving a junction below its exit lane's limit
  prediction_lanes: 4  # the road prediction is a mixture over at most this many of the lanes the car may be on (1: the likeliest lane only)
  learn_speed_factor: true  # the road tracker learns the car's cruising speed over the lanes' limits (SUMO's speedFactor); its free-flow model and prediction speed the car up to that
  junction_approach: true  # the road prediction brakes before a junction for the way out it takes: to a turn's limit, on a link without the right of way to the speed SUMO's drivers approach one at, to a stop at a stop sign
target_model:
  alpha: 0.6  # Singer correlation, 1/s
  sigma_a: 0.66  # Singer acceleration sigma, m/s^2
radar:
  sigma_r_m: [5, 7.5]  # range noise per UAV, m
  sigma_phi_deg: [3.5, 2]  # azimuth noise per UAV, deg
  max_range_m: 0  # 0 = unlimited
  detection_probability: 1
  occlusion: false  # buildings block the line of sight (docs/contract.md)
  building_height_m: 10  # for a building whose data give no height, m
ekf:
  init_velocity_sigma_mps: 10
  init_acceleration_sigma_mps2: 2
  gate_probability: 0  # 0 = no gate
fusion:
  enabled: true
uav:
  count: 2
  v0: 40  # nominal speed, m/s
  vmax: 10  # |u_v - v0| limit, m/s
  wmax: 0.2  # |u_omega| limit, rad/s
  tau_v: 0.3333333333333333
  tau_w: 0.3333333333333333
  hard_limits: true  # the aircraft saturates commands
  truth_substeps: 10
  altitude_m: 150  # flight altitude above the ground, m (Dryden's scales)
wind:
  speed_mps: 0  # steady wind speed, m/s
  from_deg: 0  # direction it blows from, deg clockwise from north
  turbulence: none  # none | light | moderate | severe (Dryden, MIL-F-8785C)
  compensation: true  # the laws use each aircraft's wind estimate
  estimate_tau_s: 10  # averaging time of the wind estimate, s
  phase_relief: true  # the NMPC's phase weight gives way when the wind eats the airspeed margin
standoff:
  rd: 500  # desired standoff distance, m
  rc: 30  # collision radius, m
nmpc:
  horizon: 16  # N
  solver: "riccati"
  prediction: "exact_lag"
  phase_term: "angular"  # paper: eq. 29's inner product (scaled by the ranges); angular: 1 - cos of the gap error
  orbit_restart: true  # also solve from the nominal orbit, keep the better
  terminal_cost: "orbit_tangent"  # cost-to-go beyond the horizon: none (the paper's terminal terms only); orbit_tangent: pt (1 - cos) of the last predicted heading against the orbit's tangent
  pr: 1e+06
  pd: 5e+06
  qr: -1  # -1 = pr/N
  qd: -1  # -1 = pd/N
  pt: 1e+06  # terminal orbit-tangent weight (terminal_cost orbit_tangent)
  rv: 100
  rw: 50
  mu_v: 1000
  mu_w: 1000
  mu_c: 1000
  max_iterations: 30
  tolerance: 1e-09
  initial_step: 0.3
  step_shrink: 0.8
lvfg:
  kv: 0.12
  kw: 2
  exact_heading_rate: false
  heading_for_speed: true  # the field's heading is solved for the airspeed the phase loop commands (false: for vd, the paper)
link:
  delay_steps: 0
  loss_probability: 0
  burst_length: 0  # mean steps; 0 = off
  timeout_steps: 6  # > delay_steps
fault:
  uav: -1  # slot lost; -1 = none
  at_s: 0  # s since the target departed
placement:
  min_range_factor: 1.4
  max_range_factor: 2.2
  min_phase_gap_deg: 60
traffic:
  period_s: 2  # 0 = no background traffic
  warmup_s: 120
  target_min_route_m: 2000
  target_continuous: true
  time_to_teleport_s: 300
