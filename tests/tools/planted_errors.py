#!/usr/bin/env python3
"""Plants one error at a time in a model's source and checks that its test catches it.

Each entry below changes one sign, frame, transpose or scale in the project's code (the text
must occur exactly once), rebuilds the test named beside it, and runs it: the planted error is
caught when the test fails. The source is put back after each entry (also on Ctrl-C), and the
test rebuilt from it at the end, so nothing planted stays.

  tests/tools/planted_errors.py [--build-dir build] [--only NAME ...] [--markdown]

Exit 0: every planted error was caught; 1: one was not (its test passed); 2: bad input (a
text to change not found once, a build that failed on the planted code).
docs/testing.md, "Planted errors", lists the table this prints.
"""
import argparse
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]

# name, file, text, planted text, test binary, gtest filter, what the error is
PLANTS = [
    ("mixer-rotors-2-4", "plant/src/rotors.cc",
     "      -a, +a, +a, -a,       //\n      -a, +a, -a, +a,       //\n      -c, -c, +c, +c;",
     "      -a, -a, +a, +a,       //\n      -a, +a, -a, +a,       //\n      -c, +c, +c, -c;",
     "test_rotors", "Rotors.ARotorsForceGivesTheWrenchOfItsPositionAndSpin",
     "rotors 2 and 4 swapped in the mixer"),
    ("allocation-no-roll", "plant/src/rotors.cc",
     "const double r = widest > H ? H / widest : 1.0;",
     "const double r = widest > H ? 0.0 : 1.0;",
     "test_rotors", "Rotors.AtZeroThrustARollBeyondTheRangeGetsTheLargestRollThatFitsNotNone",
     "roll/pitch dropped when they do not fit (the old step 3)"),
    ("allocation-yaw-sign", "plant/src/rotors.cc",
     "out.forces = Vec4(c - r * u - z, c + r * u - z, c + r * v + z, c - r * v + z);",
     "out.forces = Vec4(c - r * u + z, c + r * u + z, c + r * v - z, c - r * v - z);",
     "test_rotors", "Rotors.YawIsGivenUpFirstRollPitchAndThrustKept",
     "the yaw delivered with the wrong sign when saturated"),
    ("lag-sign", "plant/include/quad/plant/rotors.h",
     "return (speeds_cmd - speeds) / p.time_constant;",
     "return (speeds - speeds_cmd) / p.time_constant;",
     "test_rotors", "RotorBody.EachMotorFollowsTheFirstOrderLagToFourthOrder",
     "the motor lag's sign"),
    ("lag-scale", "plant/include/quad/plant/rotors.h",
     "return (speeds_cmd - speeds) / p.time_constant;",
     "return (speeds_cmd - speeds) / (2.0 * p.time_constant);",
     "test_rotors", "RotorBody.EachMotorFollowsTheFirstOrderLagToFourthOrder",
     "the motor lag's time constant doubled"),
    ("drag-frame", "plant/src/rigid_body.cc",
     "const Vec3 air_B = R_WB.transpose() * (x.v_W - env->wind_W);\n"
     "    const Vec3 drag_W = -(R_WB * params_.drag.cwiseProduct(air_B));",
     "const Vec3 air_B = R_WB * (x.v_W - env->wind_W);\n"
     "    const Vec3 drag_W = -(R_WB.transpose() * params_.drag.cwiseProduct(air_B));",
     "test_environment", "Drag.AYawedBodysDragIsRDRTransposeNotItsTranspose",
     "drag as R' D R instead of R D R'"),
    ("dryden-euler-gain", "plant/src/dryden.cc",
     "s_u_ = p.intensity[0] * std::sqrt(1.0 - a_u_ * a_u_);",
     "s_u_ = p.intensity[0] * std::sqrt(2.0 * dt / T[0]);",
     "test_environment", "Dryden.TheStatisticsHoldAtCoarseStepsToo",
     "the Dryden u filter's noise gain by an Euler step"),
    ("dryden-euler-pole", "plant/src/dryden.cc",
     "a_u_ = std::exp(-dt / T[0]);", "a_u_ = 1.0 - dt / T[0];",
     "test_environment", "Dryden.TheStatisticsHoldAtCoarseStepsToo",
     "the Dryden u filter's pole by an Euler step"),
    ("dryden-world-axes", "plant/src/environment.cc",
     "if (turbulence_) e.wind_W += turbulence_axes_ * turbulence_->next();",
     "if (turbulence_) e.wind_W += turbulence_->next();",
     "test_environment", "Dryden.UIsAlongTheMeanWindAndVAcrossIt",
     "Dryden u along x_W, not along the mean wind"),
    ("gust-scale", "plant/src/environment.cc",
     "return 0.5 * (1.0 - std::cos(kTwoPi * (t - g.start) / g.duration)) * g.amplitude_W;",
     "return (1.0 - std::cos(kTwoPi * (t - g.start) / g.duration)) * g.amplitude_W;",
     "test_environment", "Gust.IsOneMinusCosineOverItsDuration",
     "a (1 - cos) gust twice its amplitude"),
    ("gyro-noise-scale", "plant/src/sensors.cc",
     "for (int i = 0; i < 3; ++i) n[i] = sigma[i] * normal_(rng_);",
     "for (int i = 0; i < 3; ++i) n[i] = 1.2 * sigma[i] * normal_(rng_);",
     "test_sensors", "Sensors.TheGyrosWhiteNoiseHasItsStandardDeviationPerSample",
     "every channel's noise 20 % too large"),
    ("bias-walk-scale", "plant/src/sensors.cc",
     "bias_ += std::sqrt(dt_) * noise(p_.gyro.bias_walk);",
     "bias_ += dt_ * noise(p_.gyro.bias_walk);",
     "test_sensors", "Sensors.TheGyroBiasStartsWhereToldAndWalksWithSigmaTimesTheRootOfDt",
     "the gyro bias walk by sigma dt instead of sigma sqrt(dt)"),
    ("latency-off-by-one", "plant/src/sensors.cc",
     "if (due) c.in_flight.emplace_back(k_ + c.latency, sampled);",
     "if (due) c.in_flight.emplace_back(k_ + c.latency + (c.latency > 0 ? 1 : 0), sampled);",
     "test_sensors", "Sensors.TheAttitudeAndTheRateKeepTheirOwnRatesAndLatencies",
     "every late channel one step later than its latency"),
    ("geometric-feedforward-sign", "core/attitude_controller/src/geometric_attitude.cc",
     "const Vec3 feedforward = w.cross(w_bar_d) - g.dR * in.w_d_dot_B;",
     "const Vec3 feedforward = -w.cross(w_bar_d) - g.dR * in.w_d_dot_B;",
     "test_geometric_attitude", "GeometricAttitude.AwayFromTheDesiredMotionTheRateErrorObeysTheClosedForm",
     "the sign of the geometric law's Omega x R'R_d Omega_d"),
    ("geometric-feedforward-dropped", "core/attitude_controller/src/geometric_attitude.cc",
     "const Vec3 feedforward = w.cross(w_bar_d) - g.dR * in.w_d_dot_B;",
     "const Vec3 feedforward = 0.0 * w.cross(w_bar_d) - g.dR * in.w_d_dot_B;",
     "test_geometric_attitude", "GeometricAttitude.AwayFromTheDesiredMotionTheRateErrorObeysTheClosedForm",
     "the geometric law's Omega x R'R_d Omega_d dropped"),
    ("geometric-transpose", "core/attitude_controller/src/geometric_attitude.cc",
     "const Vec3 w_bar_d = g.dR * in.w_d_B;",
     "const Vec3 w_bar_d = g.dR.transpose() * in.w_d_B;",
     "test_geometric_attitude", "GeometricAttitude.AwayFromTheDesiredMotionTheRateErrorObeysTheClosedForm",
     "R_d'R for R'R_d in the geometric law's feedforward"),
    ("geometric-accel-sign", "core/attitude_controller/src/geometric_attitude.cc",
     "const Vec3 feedforward = w.cross(w_bar_d) - g.dR * in.w_d_dot_B;",
     "const Vec3 feedforward = w.cross(w_bar_d) + g.dR * in.w_d_dot_B;",
     "test_geometric_attitude", "GeometricAttitude.AwayFromTheDesiredMotionTheRateErrorObeysTheClosedForm",
     "the sign of the geometric law's Omega_d_dot term"),
    ("adaptive-rate-sign", "core/attitude_controller/src/attitude_controller.cc",
     "e.w_r_dot = -in.w_B.cross(e.w_bar_d) + e.dR * in.w_d_dot_B + k_eps * d_eps_dot;",
     "e.w_r_dot = in.w_B.cross(e.w_bar_d) + e.dR * in.w_d_dot_B + k_eps * d_eps_dot;",
     "test_attitude_controller", "*", "the sign of -S(w) w_bar_d in the adaptive law's w_r_dot"),
    ("adaptive-update-sign", "core/attitude_controller/src/attitude_controller.cc",
     "state_.theta_hat += dt * (P.Gamma * (Y.transpose() * e.xi));",
     "state_.theta_hat -= dt * (P.Gamma * (Y.transpose() * e.xi));",
     "test_attitude_controller", "*", "the adaptive law's update of theta_hat, eq. (19), negated"),
    ("finite-difference-scale", "core/observer/src/velocity_estimator.cc",
     "return (in.p_W - p_last_) / elapsed_;",
     "return (in.p_W - p_last_) / (2.0 * elapsed_);",
     "test_velocity_estimator", "*", "the finite difference over twice its interval"),
    ("failsafe-torque-sign", "plant/src/failsafe.cc",
     "u.tau_B = body.inertia.cwiseProduct(c.kp * a_B - c.kd * x.w_B);",
     "u.tau_B = body.inertia.cwiseProduct(-c.kp * a_B - c.kd * x.w_B);",
     "test_failsafe_rotors", "Axes/FailsafeThroughRotors.*",
     "the failsafe's levelling torque reversed"),
]


def run(cmd, **kw):
    return subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, **kw)


def build(build_dir, target):
    return run(["cmake", "--build", str(build_dir), "--target", target, "-j2"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build-dir", default=str(ROOT / "build"),
                    help="a configured build of the project with the tests (default: build)")
    ap.add_argument("--only", nargs="+", metavar="NAME",
                    help="plant only these (names in the first column)")
    ap.add_argument("--markdown", action="store_true", help="print the table as Markdown")
    args = ap.parse_args()
    build_dir = pathlib.Path(args.build_dir)
    if not (build_dir / "CMakeCache.txt").exists():
        print(f"planted_errors.py: {build_dir}: not a configured build (CMakeCache.txt missing)",
              file=sys.stderr)
        return 2
    plants = PLANTS
    if args.only:
        known = {p[0] for p in PLANTS}
        unknown = [n for n in args.only if n not in known]
        if unknown:
            print(f"planted_errors.py: unknown name(s): {', '.join(unknown)}", file=sys.stderr)
            return 2
        plants = [p for p in PLANTS if p[0] in args.only]
    rows, missed, broken = [], 0, 0
    for i, (name, rel, text, planted, test, gfilter, what) in enumerate(plants, 1):
        path = ROOT / rel
        original = path.read_text()
        if original.count(text) != 1:
            print(f"planted_errors.py: {rel}: the text of '{name}' occurs "
                  f"{original.count(text)} times, not once", file=sys.stderr)
            return 2
        print(f"[{i}/{len(plants)}] {name}: {what} ({rel}) -> {test}", flush=True)
        try:
            path.write_text(original.replace(text, planted))
            b = build(build_dir, test)
            if b.returncode != 0:
                print(b.stdout[-2000:], file=sys.stderr)
                result = "does not build"
                broken += 1
            else:
                t = run([str(build_dir / "bin" / test), f"--gtest_filter={gfilter}"])
                caught = t.returncode != 0
                result = "caught" if caught else "NOT caught"
                missed += not caught
        finally:
            path.write_text(original)
        rows.append((name, what, rel, f"{test} ({gfilter})", result))
        print(f"    {result}", flush=True)
    for test in sorted({p[4] for p in plants}):
        if build(build_dir, test).returncode != 0:
            print(f"planted_errors.py: {test} does not build from the restored source",
                  file=sys.stderr)
            return 2
    if args.markdown:
        print("| planted error | where | test | result |\n|---|---|---|---|")
        for name, what, rel, test, result in rows:
            print(f"| {what} (`{name}`) | `{rel}` | `{test}` | {result} |")
    print(f"planted_errors.py: {len(rows) - missed - broken} of {len(rows)} caught"
          f"{f', {missed} not caught' if missed else ''}"
          f"{f', {broken} did not build' if broken else ''}")
    return 2 if broken else (1 if missed else 0)


if __name__ == "__main__":
    sys.exit(main())
