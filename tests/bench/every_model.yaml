# The paper's vehicle with every model beyond the paper on at once, for the benchmarks
# (deploy/bench.sh: its per-step cost against the paper's, in the reference loop and in
# lock-step): vehicle 3 of deploy/scenarios/sensors.yaml (rotors, wind with turbulence, drag,
# a sine torque, the geometric attitude law, the sensors) at the paper's 1 kHz for 40 s.
name: every_model
dt: 0.001
duration: 40.0
gravity: 9.8
seed: 1
realtime:
  physics_dt: 0.001
  control_dt: 0.002
  deadline_periods: 8
vehicle_defaults:
  mass: 1.0                          # [kg]
  inertia: [0.01, 0.05, 0.05]        # diag(J) [kg m^2], unknown to the controller
  initial:
    position: [2.5, 2.5, 0.0]        # [m]: the paper's start
    attitude: [0.8924, 0.0, 0.2588, 0.3696]
  gains:
    K1: [4, 3, 15]
    K2: [5, 3.5, 8]
    L1: [10, 15, 16]
    L2: [16, 36, 60]
    K_xi: [3, 3, 3]
    k_eps: 2
    Gamma: [0.02, 0.02, 0.01]
    lambda: 5
    filter: cutoff
  trajectory:
    type: paper                      # eq. (36)
  sensors:
    position: {rate: 100, latency: 0.002, noise: 0.001}   # [Hz], [s], [m]
    attitude: {noise: 0.001}                              # [rad], every step
    gyro: {noise: 0.005, bias_walk: 0.0005}               # [rad/s], [rad/s/sqrt(s)]
vehicles:
  - id: 0
    initial:
      position: [3.3, 0.0, 2.0]      # [m]: p_d(0) = (3, 0, 2.5), 0.58 m away
      attitude: [1.0, 0.0, 0.0, 0.0]
    observer_initial:
      position: [3.3, 0.0, 2.0]      # p_hat(0) = p(0) [m]
    rotors:
      arm_length: 0.2                # [m]
      thrust_coefficient: 1.0e-5     # [N s^2/rad^2]: hover at 495 rad/s
      torque_coefficient: 2.0e-7     # [N m s^2/rad^2]
      time_constant: 0.03            # [s]
      speed_min: 100.0               # [rad/s]
      speed_max: 700.0               # [rad/s]
    wind:
      mean: [0.5, 0.0, 0.0]          # [m/s]
      turbulence:
        intensity: [0.5, 0.5, 0.25]  # [m/s]
        length_scale: [15.4, 15.4, 2.0]
        airspeed: 2.0
    drag: [0.1, 0.1, 0.2]            # [N s/m]
    disturbances:
      - {torque: [0.0, 0.0, 0.002], shape: sine, frequency: 0.5}
    attitude_law: geometric
