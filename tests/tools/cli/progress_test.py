#!/usr/bin/env python3
"""Progress lines (tools/runner/progress.h): on a terminal, `bifurc run`, `suite`, `dataset`
and `sweep` print their long stages' progress on stderr (done/total, elapsed, time left); with
--quiet, or when stderr is a pipe, nothing. stderr is a pty here (python's pty module) and stdout
a pipe; BIFURC_PROGRESS_INTERVAL_S=0 prints every update, so short runs suffice.

    tests/tools/cli/progress_test.py build/bin/bifurc
"""
import os
import re
import subprocess
import sys
import tempfile

BIFURC = os.path.realpath(sys.argv[1])
ENV = dict(os.environ, BIFURC_PROGRESS_INTERVAL_S="0")
SHORT = ["--set", "scan.length_mm=20"]  # 13 frames at 50 mm/s, 30 fps
failures = []


def run(args, tty):
    """(exit code, stderr text) of bifurc ARGS, stderr a pty when `tty`, else a pipe."""
    if tty:
        master, slave = os.openpty()
        p = subprocess.Popen([BIFURC] + args, stdout=subprocess.DEVNULL, stderr=slave, env=ENV)
        os.close(slave)
        chunks = []
        while True:
            try:
                data = os.read(master, 65536)
            except OSError:  # EIO: the child closed the pty
                break
            if not data:
                break
            chunks.append(data)
        os.close(master)
        return p.wait(), b"".join(chunks).decode()
    p = subprocess.run([BIFURC] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=ENV)
    return p.returncode, p.stderr.decode()


def expect(name, ok, detail):
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else ": " + detail))
    if not ok:
        failures.append(name)


def progress_lines(text, label):
    """The (done, total) of every progress update of `label` ("bifurc run: frames")."""
    pat = re.escape(label) + r" (\d+)/(\d+), (\d+\.\d) s elapsed(, (\d+\.\d) s left)?"
    return [(int(m.group(1)), int(m.group(2))) for m in re.finditer(pat, text)]


with tempfile.TemporaryDirectory() as tmp:
    # bifurc run on a terminal: frame updates counting up to 13/13, the line ended.
    rc, err = run(["run", "scenarios/default.yaml"] + SHORT + ["--out", tmp + "/run"], tty=True)
    frames = progress_lines(err, "bifurc run: frames")
    expect("run on a pty exits 0", rc == 0, "exit %d: %s" % (rc, err))
    expect("run on a pty shows frames done/total", len(frames) >= 2 and frames[-1] == (13, 13)
           and all(t == 13 for _, t in frames) and [d for d, _ in frames] == sorted(d for d, _ in frames),
           repr(err[-400:]))
    expect("run's progress line is rewritten in place and ended", "\r" in err and err.rstrip(" ").endswith("\n"),
           repr(err[-200:]))
    # The same with --quiet, and with stderr a pipe: nothing at all.
    rc, err = run(["run", "scenarios/default.yaml"] + SHORT + ["--quiet", "--out", tmp + "/q"], tty=True)
    expect("run --quiet on a pty prints nothing on stderr", rc == 0 and err == "", repr(err[:300]))
    rc, err = run(["run", "scenarios/default.yaml"] + SHORT + ["--out", tmp + "/pipe"], tty=False)
    expect("run with stderr a pipe prints nothing on stderr", rc == 0 and err == "", repr(err[:300]))
    # The segmentation of a per-frame backend (classical) has its own line.
    rc, err = run(["run", "scenarios/default.yaml"] + SHORT +
                  ["--set", "segmentation.backend=classical", "--out", tmp + "/cl"], tty=True)
    seg = progress_lines(err, "bifurc run: segmentation")
    expect("classical segmentation shows frames done/total", rc == 0 and seg and seg[-1] == (13, 13),
           repr(err[-400:]))
    # bifurc sweep: rows.
    rc, err = run(["sweep", "scenarios/default.yaml"] + SHORT +
                  ["--param", "pipeline.delta_bd_mm=5,10,15", "--no-figures", "--out", tmp + "/sw"], tty=True)
    rows = re.findall(r"bifurc sweep: (\d+)/3 rows, (\d+\.\d) s elapsed", err)
    expect("sweep on a pty shows rows done/total", rc == 0 and rows and rows[-1][0] == "3", repr(err[-400:]))
    rc, err = run(["sweep", "scenarios/default.yaml"] + SHORT +
                  ["--param", "pipeline.delta_bd_mm=5,10,15", "--no-figures", "--out", tmp + "/sw2"], tty=False)
    # (its plan line, "3 configuration(s) x 1 anatomy = 3 rows", is not progress and stays)
    expect("sweep with stderr a pipe prints no progress", rc == 0 and "\r" not in err and " rows, " not in err,
           repr(err[:300]))
    # bifurc suite: each run's frames, labelled with the run.
    with open(tmp + "/suite.yaml", "w") as f:
        f.write("name: p\nruns:\n  - {scenario: %s/scenarios/default.yaml, seeds: 1..2, set: {scan.length_mm: 20}}\n"
                % os.getcwd())
    rc, err = run(["suite", tmp + "/suite.yaml", "--out", tmp + "/su"], tty=True)
    expect("suite on a pty shows each run's frames",
           rc == 0 and progress_lines(err, "bifurc suite: run 2/2 frames")[-1:] == [(13, 13)], repr(err[-400:]))
    # bifurc dataset: each anatomy's frames (its per-anatomy summary lines stay as they were).
    rc, err = run(["dataset", "scenarios/default.yaml", "--seeds", "1..2"] + SHORT + ["--out", tmp + "/ds"], tty=True)
    expect("dataset on a pty shows each anatomy's frames",
           rc == 0 and progress_lines(err, "bifurc dataset: anatomy 2/2 frames")[-1:] == [(13, 13)],
           repr(err[-400:]))
    rc, err = run(["dataset", "scenarios/default.yaml", "--seeds", "1..2"] + SHORT + ["--quiet", "--out", tmp + "/dq"],
                  tty=True)
    expect("dataset --quiet on a pty prints nothing on stderr", rc == 0 and err == "", repr(err[:300]))

sys.exit(1 if failures else 0)
