"""What the measurement tools (deploy/bench_scale.py, deploy/fault_sweep.py) share: the
build's programs, one DDS domain's flights and their clean-up, the numbers of a run from its
status files (logs/*.status.json, summary.json), and medians.

A run's numbers come from the files the programs write for machines, never from their logs:
  logs/launch.status.json   every child's CPU seconds and peak memory (cpu_s, max_rss_kb)
  logs/<role>-<i>.status.json  each process's counters (deadline_missed, loop_latency, ...)
  summary.json              the recorder's (or reference runner's) summary
"""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parents[1]  # the repository


class BenchError(Exception):
    """A measurement that cannot go on: the message says what and where; `code` is the exit
    status (2: bad input or no build, as quad/cli/exit_code.h's BadInput; 1: a failure)."""

    def __init__(self, message, code=1):
        super().__init__(message)
        self.code = code


def bin_dir(required=("quad_launch",)):
    """BUILD_DIR/bin (default build/bin), with the programs `required` in it."""
    b = pathlib.Path(os.environ.get("BUILD_DIR", HERE / "build")) / "bin"
    for exe in required:
        if not os.access(b / exe, os.X_OK):
            raise BenchError(f"{b / exe} missing: build first (deploy/setup.sh)", 2)
    return b


def median(xs):
    xs = sorted(float(x) for x in xs)
    if not xs:
        raise BenchError("median of nothing")
    n = len(xs)
    return xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2])


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise BenchError(f"{path}: {e}") from None


class Run:
    """The files of one launched run in `folder`."""

    def __init__(self, folder, rc):
        self.folder = pathlib.Path(folder)
        self.rc = rc

    def status(self, name):
        return read_json(self.folder / "logs" / f"{name}.status.json")

    def processes(self):
        """Every process's status file but the launcher's, by name."""
        out = {}
        for p in sorted((self.folder / "logs").glob("*.status.json")):
            name = p.name[: -len(".status.json")]
            if not name.startswith("launch"):
                out[name] = read_json(p)
        return out

    def children(self):
        return self.status("launch").get("children", [])

    def cpu_s(self, roles=None):
        """CPU seconds (user + system) of the run's processes (of `roles` only, if given)."""
        return sum(c.get("cpu_s") or 0.0 for c in self.children()
                   if roles is None or c.get("role") in roles)

    def peak_mem_mib(self, roles=None):
        """The sum of the processes' peak resident memory [MiB]."""
        return sum(c.get("max_rss_kb") or 0 for c in self.children()
                   if roles is None or c.get("role") in roles) / 1024.0

    def summary(self):
        return read_json(self.folder / "summary.json")


class Domain:
    """One DDS domain's flights, in a work folder; on leaving, every process still on the
    domain is stopped and the shared-memory files it left are removed (deploy/shm_cleanup.sh's
    stop_domain: the one way the scripts and tests end a domain's run)."""

    def __init__(self, domain, bin_path):
        self.domain = domain
        self.bin = bin_path
        self.work = pathlib.Path(tempfile.mkdtemp(prefix="quad_bench."))
        self.marker = self.work / ".started"
        self.marker.touch()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()
        shutil.rmtree(self.work, ignore_errors=True)
        return False

    def stop(self):
        subprocess.run(["bash", "-c", 'source "$0/deploy/shm_cleanup.sh"; stop_domain "$1" "$2"',
                        str(HERE), str(self.domain), str(self.marker)], check=False)

    def launch(self, folder, args, tries=1, must_succeed=True, log=None, wrap=()):
        """quad_launch -o FOLDER -D DOMAIN --no-figures ARGS, tried up to `tries` times (a
        start-up that failed is stopped and cleaned before the next); the Run of the last try.
        With must_succeed, a run that failed every time ends the measurement with its log.
        `wrap`: a command the launcher runs under (e.g. perf stat ... --)."""
        folder = pathlib.Path(folder)
        for attempt in range(1, tries + 1):
            shutil.rmtree(folder, ignore_errors=True)
            log_path = self.work / "launch.log"
            with open(log_path, "w") as out:
                rc = subprocess.run([*map(str, wrap), str(self.bin / "quad_launch"), "-o",
                                     str(folder), "-D", str(self.domain), "--no-figures",
                                     *map(str, args)],
                                    stdout=out, stderr=subprocess.STDOUT).returncode
            if folder.is_dir():
                shutil.copy(log_path, folder / "launch.log")
            if rc == 0 or not must_succeed:
                if attempt > 1:
                    say(f"    (the run's start-up failed {attempt - 1} time(s) before)")
                return Run(folder, rc)
            self.stop()
        tail = [l for l in open(log_path).read().splitlines() if "RTPS_" not in l][-20:]
        raise BenchError(f"quad_launch {' '.join(map(str, args))} failed (exit {rc}):\n"
                         + "\n".join(tail))

    def _pingpong(self, *args, n=10000):
        out = subprocess.run([str(self.bin / "dds_pingpong"), *args, "--domain", str(self.domain),
                              "-n", str(n)], capture_output=True, text=True).stdout
        for line in out.splitlines():
            if "round_trips" in line:
                return float(line.split("mean_us=")[1].split()[0])
        raise BenchError(f"dds_pingpong {' '.join(args)}: no round_trips line")

    def floor_pingpong(self, n=10000):
        """The mean round trip [us] between two processes (the services' participant, QoS and
        handler model): the floor of a step's hops."""
        pong = subprocess.Popen([str(self.bin / "dds_pingpong"), "pong", "--domain",
                                 str(self.domain)], stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        try:
            return self._pingpong("ping", n=n)
        finally:
            pong.send_signal(2)
            pong.wait()

    def floor_ring(self, n=10000):
        """The mean loop time [us] of a ring of four processes placed on the cores as the
        launcher places the roles (plant and attitude on one core, observer and position on
        the other): two of its hops within a core, two across."""
        cpus = [0, 1, 1, 0]
        pin = lambda c: ["taskset", "-c", str(c)] if (os.cpu_count() or 1) >= 2 else []
        relays = [subprocess.Popen(pin(cpus[i]) + [str(self.bin / "dds_pingpong"), "relay",
                                                   "--hop", str(i), "--domain", str(self.domain)],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                  for i in (1, 2, 3)]
        try:
            out = subprocess.run(pin(cpus[0]) + [str(self.bin / "dds_pingpong"), "ping", "--hops",
                                                 "4", "--domain", str(self.domain), "-n", str(n)],
                                 capture_output=True, text=True).stdout
            for line in out.splitlines():
                if "round_trips" in line:
                    return float(line.split("mean_us=")[1].split()[0])
            raise BenchError("dds_pingpong ring: no round_trips line")
        finally:
            for r in relays:
                r.send_signal(2)
            for r in relays:
                r.wait()


# What a lock-step step costs the kernel, counted by perf stat over every process of a run.
STEP_EVENTS = {"syscalls": "raw_syscalls:sys_enter", "gettid": "syscalls:sys_enter_gettid",
               "futex": "syscalls:sys_enter_futex", "context_switches": "context-switches",
               "cpu_migrations": "cpu-migrations"}


def perf_counts(path):
    """The counts of `perf stat -x,` output in `path`, by STEP_EVENTS name."""
    by_event = {v: k for k, v in STEP_EVENTS.items()}
    out = {}
    for line in open(path):
        f = line.strip().split(",")
        if len(f) > 2 and f[2] in by_event:
            if not f[0].isdigit():
                raise BenchError(f"{path}: perf could not count {f[2]} ({f[0]}): as root, with "
                                 "tracefs mounted")
            out[by_event[f[2]]] = int(f[0])
    missing = set(STEP_EVENTS) - set(out)
    if missing:
        raise BenchError(f"{path}: no count of {', '.join(sorted(missing))}")
    return out


def step_counts(domain, n, short_s=1, long_s=4):
    """Per lock-step step of n vehicles (the loop alone): system calls (gettid and futex among
    them), context switches and CPU migrations of every process, the difference of a long_s
    and a short_s run divided by their difference in steps (start-up and shut-down cancel);
    and the long run's steps/s. Needs perf (Debian: linux-perf) and root for the tracepoints."""
    if not shutil.which("perf"):
        raise BenchError("perf missing (apt-get install linux-perf)", 2)
    counts, steps, sps = {}, {}, 0.0
    for sim in (short_s, long_s):
        scen = fleet_scenario(n, domain.work / f"count{n}_{sim}.yaml", duration=sim)
        stat = domain.work / f"count{n}_{sim}.perf"
        run = domain.launch(domain.work / f"count{n}_{sim}", ["-s", scen, "--no-recorder"],
                            wrap=["perf", "stat", "-x,", "-o", stat, "-e",
                                  ",".join(STEP_EVENTS.values()), "--"])
        counts[sim] = perf_counts(stat)
        p = run.status("plant-0")
        steps[sim] = p["steps"] if "steps" in p else round(p["steps_per_s"] * p["wall_s"])
        sps = p["steps_per_s"]
    d = steps[long_s] - steps[short_s]
    if d <= 0:
        raise BenchError(f"step_counts: {steps[long_s]} steps in {long_s} s, {steps[short_s]} "
                         f"in {short_s} s")
    out = {k: round((counts[long_s][k] - counts[short_s][k]) / d, 1) for k in STEP_EVENTS}
    out["steps_per_s"] = round(sps)
    return out


def wake_pingpong(bin_path, cpus, n=20000):
    """The futex wake-up round trip between two threads pinned to `cpus` (wake_pingpong):
    {p50_us, p90_us, mean_us}."""
    out = subprocess.run([str(bin_path / "wake_pingpong"), "-n", str(n), "--cpus",
                          ",".join(map(str, cpus))], capture_output=True, text=True)
    for line in out.stdout.splitlines():
        if line.startswith("wake_pingpong "):
            kv = dict(f.split("=", 1) for f in line.split()[1:])
            return {k: float(kv[k]) for k in ("p50_us", "p90_us", "mean_us")}
    raise BenchError(f"wake_pingpong --cpus {cpus}: {out.stderr.strip() or 'no result line'}")


def machine():
    """This machine, as a bench names it: cores, CPU model, memory, kernel."""
    model = ""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem_gib = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30
    return {"cores": os.cpu_count(), "cpu": model, "memory_gib": round(mem_gib, 1),
            "kernel": os.uname().release}


def run_tool(main):
    """Runs a tool's main(): a BenchError ends it with its message and code, Ctrl-C with 130."""
    name = pathlib.Path(sys.argv[0]).name
    try:
        sys.exit(main() or 0)
    except BenchError as e:
        print(f"{name}: {e}", file=sys.stderr)
        sys.exit(e.code)
    except KeyboardInterrupt:
        sys.exit(130)


def say(*a):
    print(*a, flush=True)


def fleet_scenario(n, path, **kw):
    """deploy/fleet_scenario.py N [--duration S --control-hz F --physics-hz F] -o PATH."""
    args = [sys.executable, str(HERE / "deploy/fleet_scenario.py"), str(n), "-o", str(path)]
    for k, v in kw.items():
        args += ["--" + k.replace("_", "-"), str(v)]
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
    return path
