# The paper's Section 5 scenario (Hirata-Acosta, Pliego-Jimenez, Cruz-Hernandez), exactly:
# Table 1 gains, the initial state of Section 5, the reference of eq. (36), 40 s.
# The observer start is not given in the paper; p_hat(0) = v_hat(0) = 0 ("the initial position
# and observer error are relatively large"). Format: deploy/scenarios/README.md.
name: paper
dt: 0.001          # [s] plant (RK4) and controller step: 1 kHz
duration: 40.0     # [s]
gravity: 9.8       # [m/s^2]
realtime:          # used by the distributed real-time mode only
  physics_dt: 0.001      # [s] plant integration on the wall clock (1 kHz)
  control_dt: 0.002      # [s] sensor and control period (500 Hz)
  deadline_periods: 8    # DDS deadline of the loop topics: 8 control periods (16 ms)
vehicles:
  - id: 0
    mass: 1.0                        # [kg]
    inertia: [0.01, 0.05, 0.05]      # diag(J) [kg m^2], unknown to the controller
    initial:
      position: [2.5, 2.5, 0.0]      # [m]
      velocity: [0.0, 0.0, 0.0]      # [m/s]
      attitude: [0.8924, 0.0, 0.2588, 0.3696]   # [eta, eps] (normalised on load)
      angular_velocity: [0.0, 0.0, 0.0]         # [rad/s]
    observer_initial:
      position: [0.0, 0.0, 0.0]      # p_hat(0) [m]
      velocity: [0.0, 0.0, 0.0]      # v_hat(0) [m/s]
    theta_hat_initial: [0.0, 0.0, 0.0]   # [kg m^2]
    gains:
      K1: [4, 3, 15]
      K2: [5, 3.5, 8]
      L1: [10, 15, 16]
      L2: [16, 36, 60]
      K_xi: [3, 3, 3]
      k_eps: 2
      Gamma: [0.02, 0.02, 0.01]
      lambda: 5
      filter: cutoff                 # w_d_dot = lambda s/(s + lambda) w_d (docs/math.md)
    trajectory:
      type: paper                    # eq. (36)
    limits: {}                       # none, as in the paper
