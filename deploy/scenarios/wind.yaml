# The vehicle of rotors.yaml (the paper's vehicle and gains on rotors, starting 0.58 m off the
# reference) in a 2 m/s wind with light turbulence, linear drag, a sideways gust and two
# disturbances (deploy/scenarios/README.md, "Wind and disturbances"; docs/math.md). Nothing
# here is known to the controllers or the observer: they fly the paper's law unchanged.
name: wind
dt: 0.001          # [s] plant (RK4) and controller step: 1 kHz
duration: 20.0     # [s]
gravity: 9.8       # [m/s^2]
seed: 1            # the turbulence's
# The paper's position loop has no integral action: the mean wind's drag and the payload hold
# the vehicle off its reference, and the turbulence moves it about (docs/math.md, "Wind and
# disturbances"); the verdict allows for that.
converge_within: 1.5   # [m]
realtime:
  physics_dt: 0.001
  control_dt: 0.002
  deadline_periods: 8
wind:
  mean: [2.0, 0.0, 0.0]              # [m/s] along x
  turbulence:                        # MIL-F-8785C low altitude at 2 m, light (W20 = 7.7 m/s)
    intensity: [1.52, 1.52, 0.77]    # sigma_u, sigma_v, sigma_w [m/s]
    length_scale: [15.4, 15.4, 2.0]  # L_u, L_v, L_w [m]
    airspeed: 2.0                    # [m/s]: carried past by the mean wind
  gusts:
    - {start: 12.0, duration: 1.5, amplitude: [0.0, 4.0, 0.0]}   # [s], [s], [m/s]
vehicles:
  - id: 0
    mass: 1.0                        # [kg]
    inertia: [0.01, 0.05, 0.05]      # diag(J) [kg m^2], unknown to the controller
    initial:
      position: [3.3, 0.0, 2.0]      # [m]: p_d(0) = (3, 0, 2.5), 0.58 m away
      attitude: [1.0, 0.0, 0.0, 0.0]
    observer_initial:
      position: [3.3, 0.0, 2.0]      # p_hat(0) = p(0) [m]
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
      type: paper                    # eq. (36)
    rotors:
      arm_length: 0.2                # [m]
      thrust_coefficient: 1.0e-5     # [N s^2/rad^2]: hover at 495 rad/s
      torque_coefficient: 2.0e-7     # [N m s^2/rad^2]
      time_constant: 0.03            # [s]
      speed_min: 100.0               # [rad/s]
      speed_max: 700.0               # [rad/s]: twice the hover thrust in all
    drag: [0.25, 0.25, 0.4]          # diag(D) [N s/m], body frame: 0.5 N in the mean wind
    disturbances:
      - {force: [0.0, 0.0, -1.0], shape: step, at: 15.0}    # [N]: a 0.1 kg payload from 15 s
      - {torque: [0.0, 0.0, 0.002], shape: sine, frequency: 0.5}  # [N m], [Hz]
