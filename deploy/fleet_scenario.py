#!/usr/bin/env python3
"""Writes a scenario of N quadrotors for benchmarks: the paper's vehicle, gains and circle
(radius 3 m, period 40 s, z +- 0.5 m over 10 s), one per 10 m x 10 m cell of a grid, so paths
stay 4 m apart; each starts where the paper's vehicle starts relative to its reference,
p(0) = p_d(0) + (-0.5, 2.5, -p_d,z(0)), its observer at the take-off point.

  deploy/fleet_scenario.py N [--duration S] [--control-hz HZ] [--physics-hz HZ] [-o FILE]
"""
import argparse
import math
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("n", type=int, help="vehicles, 1 to 512")
    ap.add_argument("--duration", type=float, default=10.0, help="simulated seconds (default 10)")
    ap.add_argument("--control-hz", type=float, default=500.0, help="real-time control rate (default 500)")
    ap.add_argument("--physics-hz", type=float, default=1000.0, help="real-time physics rate (default 1000)")
    ap.add_argument("-o", "--out", help="output file (default: standard output)")
    a = ap.parse_args()
    if not 1 <= a.n <= 512:
        sys.exit("fleet_scenario.py: N must be in [1, 512] (max_instances of the QoS profiles)")
    if not a.duration > 0 or not a.control_hz > 0 or not a.physics_hz >= a.control_hz:
        sys.exit("fleet_scenario.py: need duration > 0 and physics-hz >= control-hz > 0")
    cols = math.ceil(math.sqrt(a.n))
    lines = [
        f"# {a.n} quadrotors on the paper's circle, one per 10 m cell (deploy/fleet_scenario.py).",
        f"name: fleet{a.n}",
        "dt: 0.001",
        f"duration: {a.duration}",
        "gravity: 9.8",
        "realtime:",
        f"  physics_dt: {1.0 / a.physics_hz!r}",
        f"  control_dt: {1.0 / a.control_hz!r}",
        "  deadline_periods: 8",
        "vehicle_defaults:",
        "  mass: 1.0",
        "  inertia: [0.01, 0.05, 0.05]",
        "  initial:",
        "    velocity: [0, 0, 0]",
        "    attitude: [0.8924, 0.0, 0.2588, 0.3696]",
        "    angular_velocity: [0, 0, 0]",
        "  theta_hat_initial: [0, 0, 0]",
        "  gains: {K1: [4, 3, 15], K2: [5, 3.5, 8], L1: [10, 15, 16], L2: [16, 36, 60],",
        "          K_xi: [3, 3, 3], k_eps: 2, Gamma: [0.02, 0.02, 0.01], lambda: 5, filter: cutoff}",
        "  trajectory: {type: circle, radius: 3.0, period: 40.0, z_amplitude: 0.5, z_period: 10.0}",
        "vehicles:",
    ]
    for i in range(a.n):
        cx, cy, cz = 10.0 * (i % cols), 10.0 * (i // cols), 2.0
        # p_d(0) = centre + (3, 0, 0); the start is 0.5 m behind in x, 2.5 m to the side, on the ground.
        sx, sy = cx + 2.5, cy + 2.5
        lines += [f"  - id: {i}",
                  f"    initial: {{position: [{sx}, {sy}, 0]}}",
                  f"    observer_initial: {{position: [{sx}, {sy}, 0]}}",
                  f"    trajectory: {{type: circle, centre: [{cx}, {cy}, {cz}]}}"]
    text = "\n".join(lines) + "\n"
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
