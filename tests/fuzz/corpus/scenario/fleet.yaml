# Eight quadrotors flying side by side: the paper's vehicle and gains (Table 1), each on its
# own trajectory in its own 10 m x 10 m cell of a 4 x 2 grid (cell centres 10 m apart, every
# trajectory within 3 m of its centre), so their paths never come within 4 m of each other
# (checked by tests/programs/test_fleet_separation.sh on the reference run).
# Each starts on the ground where the paper's vehicle starts relative to its reference,
# p(0) = p_d(0) + (-0.5, 2.5, -p_d,z(0)); its observer starts at the known take-off point.
name: fleet
dt: 0.001
duration: 40.0
gravity: 9.8
realtime:
  physics_dt: 0.001
  control_dt: 0.002
  deadline_periods: 8
vehicle_defaults:
  mass: 1.0
  inertia: [0.01, 0.05, 0.05]
  initial:
    velocity: [0, 0, 0]
    attitude: [0.8924, 0.0, 0.2588, 0.3696]
    angular_velocity: [0, 0, 0]
  theta_hat_initial: [0, 0, 0]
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
    type: circle
    radius: 3.0
    period: 40.0
    z_amplitude: 0.5
    z_period: 10.0
vehicles:
  - id: 0
    initial: {position: [-12.5, -2.5, 0]}
    observer_initial: {position: [-12.5, -2.5, 0]}
    trajectory: {type: circle, centre: [-15, -5, 2], phase_deg: 0}
  - id: 1
    initial: {position: [-5.5, -0.5, 0]}
    observer_initial: {position: [-5.5, -0.5, 0]}
    trajectory: {type: circle, centre: [-5, -5, 2.5], radius: [3, 2], period: 30, phase_deg: 90}
  - id: 2
    initial: {position: [4.5, -2.5, 0]}
    observer_initial: {position: [4.5, -2.5, 0]}
    trajectory: {type: figure_eight, centre: [5, -5, 2], radius: [3, 2], period: 40, z_amplitude: 0.3, z_period: 20}
  - id: 3
    initial: {position: [14.5, -2.5, 0]}
    observer_initial: {position: [14.5, -2.5, 0]}
    trajectory: {type: hover, centre: [15, -5, 2]}
  - id: 4
    initial: {position: [-13.73, 9.0, 0]}
    observer_initial: {position: [-13.73, 9.0, 0]}
    trajectory: {type: figure_eight, centre: [-15, 5, 1.5], radius: [2.5, 1.5], period: 25, phase_deg: 45, z_amplitude: 0.2, z_period: 12.5}
  - id: 5
    initial: {position: [-8.5, 7.5, 0]}
    observer_initial: {position: [-8.5, 7.5, 0]}
    trajectory: {type: circle, centre: [-5, 5, 2], phase_deg: 180, z_phase_deg: 90}
  - id: 6
    initial: {position: [4.5, 5.5, 0]}
    observer_initial: {position: [4.5, 5.5, 0]}
    trajectory: {type: circle, centre: [5, 5, 3], radius: 2.0, period: 20, phase_deg: 270, z_amplitude: 0.0}
  - id: 7
    initial: {position: [17.1, 6.2, 0]}
    observer_initial: {position: [17.1, 6.2, 0]}
    trajectory: {type: figure_eight, centre: [15, 5, 2], radius: [3, 1.5], period: 35, phase_deg: 120, z_amplitude: 0.5, z_period: 17.5}
