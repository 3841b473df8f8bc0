# The paper's vehicle and gains flown with rotors (deploy/scenarios/README.md, "Rotors"): four
# rotors on 0.2 m arms, each motor a 30 ms first-order lag, forces within 0.1 .. 4.9 N (the
# four together twice the hover thrust). From the paper's start the commanded wrench needs
# rotor forces of hundreds of newtons of both signs, which no rotor gives; so this starts
# 0.58 m from the reference's first point, level, at rest, with the observer on the true
# position.
name: rotors
dt: 0.001          # [s] plant (RK4) and controller step: 1 kHz
duration: 20.0     # [s]
gravity: 9.8       # [m/s^2]
realtime:
  physics_dt: 0.001
  control_dt: 0.002
  deadline_periods: 8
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
      torque_coefficient: 2.0e-7     # [N m s^2/rad^2]: k_m / k_f = 2 cm
      time_constant: 0.03            # [s]
      speed_min: 100.0               # [rad/s]: 0.1 N
      speed_max: 700.0               # [rad/s]: 4.9 N
