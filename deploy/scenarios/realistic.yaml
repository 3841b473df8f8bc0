# A plausible 1 kg quadrotor flying the paper's reference (deploy/scenarios/README.md; docs/
# math.md, "A realistic vehicle"): four rotors on 0.2 m arms, each motor a 30 ms lag, the four
# together twice the hover thrust; a motion-capture-like position at 100 Hz with 1 mm of
# noise and 4 ms of latency; attitude and gyro at the 500 Hz loop rate with noise and a
# drifting gyro bias; light turbulence felt through drag. Nothing of the rotors, the drag or
# the wind is known to the controllers. The gains are retuned from the paper's (which leave
# 0.3 m of RMS error here): a faster observer (its bias from the unmodelled drag shrinks as
# 1/L2), stiffer horizontal position gains, and the geometric attitude law with this
# vehicle's nominal inertia. It starts 0.71 m off the reference's first point, level, at rest,
# the observer on the measured position: a start real rotors can recover from.
name: realistic
dt: 0.002          # [s] plant (RK4) and controllers: 500 Hz, as in real time
duration: 40.0
gravity: 9.8
seed: 1
converge_within: 0.5
realtime:
  physics_dt: 0.001
  control_dt: 0.002
  deadline_periods: 8
wind:
  turbulence:
    intensity: [0.5, 0.5, 0.25]      # sigma_u, sigma_v, sigma_w [m/s]: light
    length_scale: [15.4, 15.4, 2.0]  # [m]: MIL-F-8785C low altitude at 2 m
    airspeed: 2.0                    # [m/s]
vehicles:
  - id: 0
    mass: 1.0                          # [kg]
    inertia: [0.012, 0.012, 0.022]     # diag(J) [kg m^2]
    initial:
      position: [3.5, 0.0, 2.0]        # [m]: p_d(0) = (3, 0, 2.5), 0.71 m away
      attitude: [1.0, 0.0, 0.0, 0.0]
    observer_initial:
      position: [3.5, 0.0, 2.0]        # p_hat(0) = p(0) [m]
    theta_hat_initial: [0.0, 0.0, 0.0]
    gains:
      K1: [8, 8, 15]                   # the paper: [4, 3, 15]
      K2: [6, 6, 8]                    # the paper: [5, 3.5, 8]
      L1: [30, 30, 30]                 # the paper: [10, 15, 16]
      L2: [300, 300, 300]              # the paper: [16, 36, 60]
      K_xi: [3, 3, 3]                  # K_xi, k_eps, Gamma: the adaptive law's, unused here
      k_eps: 2
      Gamma: [0.02, 0.02, 0.01]
      lambda: 5
      filter: cutoff
    trajectory:
      type: paper
    rotors:
      arm_length: 0.2
      thrust_coefficient: 1.0e-5       # [N s^2/rad^2]: hover at 495 rad/s
      torque_coefficient: 2.0e-7       # [N m s^2/rad^2]
      time_constant: 0.03              # tau_m [s]
      speed_min: 100.0
      speed_max: 700.0                 # [rad/s]: 19.6 N in all, twice the hover thrust
    drag: [0.15, 0.15, 0.25]           # diag(D) [N s/m], body frame
    sensors:
      position: {rate: 100, latency: 0.004, noise: 0.001}  # [Hz], [s], [m]
      attitude: {noise: 0.001}                             # [rad], every step
      gyro: {noise: 0.005, bias_walk: 0.0005, bias_initial: [0.002, -0.001, 0.001]}  # [rad/s]
    attitude_law: {type: geometric, inertia: [0.012, 0.012, 0.022]}
