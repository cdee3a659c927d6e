#!/usr/bin/python3
"""Benchmarks of the Python module (docs/python.md; numbers go into the README, never tests):

    PYTHONPATH=build/python bench/python_stream.py [--anatomies N] [--windows W] [--frames-per-anatomy F]
        [--threads T] [--profile default|fast] [--set KEY=VALUE]... [--import-runs R]

1. The training stream's throughput: labelled 256 x 256 frames per second from
   scenarios/default.yaml with a fresh anatomy every F frames (default 100), T producer threads
   (default: all cores), over W windows (default 1) of N anatomies (default 6) of an unbounded
   stream after T warm-up anatomies; with the mean
   per-anatomy stage times (anatomy = drawing + meshing, frames = rendering). --profile fast
   trades fidelity for speed: the clean synthesizer (no realism), a coarser mesh and 256
   native samples per line (FAST below).
2. Start-up: wall milliseconds of `python3 -c "import bifurc"` against `python3 -c pass`,
   `bifurc --version` (the static front) and `bifurc-full --version` (the full CLI's load),
   median of R runs (default 15) after one warm-up.
"""

import argparse
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
FAST = ["ultrasound.realism.enabled=false", "phantom.mesh.facet_distance_mm=0.2", "phantom.mesh.facet_size_mm=3",
        "probe.samples_per_line=256"]


def wall_ms(cmd, runs, env=None):
    subprocess.run(cmd, capture_output=True, env=env, check=True)
    t = []
    for _ in range(runs):
        a = time.perf_counter()
        subprocess.run(cmd, capture_output=True, env=env, check=True)
        t.append((time.perf_counter() - a) * 1e3)
    return min(t), statistics.median(t), max(t)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--anatomies", type=int, default=6)
    ap.add_argument("--windows", type=int, default=1,
                    help="time this many windows of --anatomies anatomies one after another and print each")
    ap.add_argument("--frames-per-anatomy", type=int, default=100)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--profile", choices=("default", "fast"), default="default")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--import-runs", type=int, default=15)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build/bin"))
    ap.add_argument("--anatomy-cache", action="store_true",
                    help="let the stream read anatomies from the on-disk anatomy cache (default: off, so that "
                         "every anatomy is meshed, as a stream's fresh seeds are; a rerun would otherwise "
                         "read the last run's meshes)")
    a = ap.parse_args()
    if not a.anatomy_cache:
        os.environ["BIFURC_CACHE"] = "off"

    import bifurc

    # 1. The stream.
    overrides = (FAST if a.profile == "fast" else []) + a.set
    # An unbounded stream, as training reads it: the producers are busy from the first anatomy
    # to the last one timed (a stream of exactly N anatomies would end with one producer idle
    # while the other makes the last one). The first `threads` anatomies are the warm-up.
    s = bifurc.stream(os.path.join(ROOT, "scenarios/default.yaml"), set=overrides, seed=1,
                      count=None, frames_per_anatomy=a.frames_per_anatomy, threads=a.threads)
    it = s.anatomies()
    for _ in range(a.threads or os.cpu_count()):
        first = next(it)
    h, w = first["images"].shape[1:]
    # W windows of N anatomies one after another: each window's rate, then their median (on a
    # shared machine one window can fall in a slow moment).
    rates, frames, dt, cpu = [], 0, 0.0, 0.0
    times, render = {}, {}
    for _ in range(a.windows):
        t0, c0 = time.perf_counter(), time.process_time()
        wf = 0
        for _ in range(a.anatomies):
            anat = next(it)
            wf += anat["images"].shape[0]
            for k, v in anat["times"].items():
                times[k] = times.get(k, 0.0) + v
            for k, v in anat["render_times"].items():
                render[k] = render.get(k, 0.0) + v
        wdt, wcpu = time.perf_counter() - t0, time.process_time() - c0
        rates.append(wf / wdt)
        frames, dt, cpu = frames + wf, dt + wdt, cpu + wcpu
    it.close()  # stops the producers (and the anatomies they were making)
    n = a.anatomies * a.windows
    print(f"stream ({a.profile} profile{', ' + ' '.join(a.set) if a.set else ''}"
          f"{', anatomy cache on' if a.anatomy_cache else ''}): {frames} labelled {w}x{h} frames from {n} fresh anatomies ({a.frames_per_anatomy} frames each), "
          f"{s.threads or os.cpu_count()} producer threads on {os.cpu_count()} cores: {dt:.2f} s, {frames / dt:.1f} frames/s")
    if a.windows > 1:
        print(f"  {a.windows} windows of {a.anatomies} anatomies: " + ", ".join(f"{r:.0f}" for r in rates) +
              f" frames/s (median {statistics.median(rates):.0f})")
    # CPU seconds of every thread of this process: on a shared machine the wall time measures
    # the load; frames per CPU-second times the cores is what idle cores would give.
    print(f"  CPU {cpu:.2f} s: {frames / cpu:.1f} frames per CPU-second, {os.cpu_count() * frames / cpu:.0f} frames/s "
          f"on {os.cpu_count()} idle cores")
    print("  mean per anatomy (s, one thread each): " +
          ", ".join(f"{k} {v / n:.3f}" for k, v in times.items() if v / n >= 0.0005))
    print("  of the frames stage, per anatomy (s): " +
          ", ".join(f"{k} {v / n:.3f}" for k, v in render.items() if v / n >= 0.0005))
    print(f"  load average: {os.getloadavg()[0]:.2f}")

    # 2. Start-up.
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "build/python"))
    rows = [("python3 -c pass", [sys.executable, "-c", "pass"], env),
            ("python3 -c 'import bifurc'", [sys.executable, "-c", "import bifurc"], env),
            ("python3 -c 'import bifurc, numpy'", [sys.executable, "-c", "import bifurc, numpy"], env),
            ("bifurc --version", [os.path.join(a.bin, "bifurc"), "--version"], None),
            ("bifurc-full --version", [os.path.join(a.bin, "bifurc-full"), "--version"], None)]
    print(f"start-up, wall ms (min / median / max of {a.import_runs}):")
    for label, cmd, e in rows:
        lo, med, hi = wall_ms(cmd, a.import_runs, e)
        print(f"  {label:34s} {lo:7.1f} {med:7.1f} {hi:7.1f}")


if __name__ == "__main__":
    main()
