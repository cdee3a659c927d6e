#!/usr/bin/env python3
"""Issue 25 measurement (docs/results.md, "Vessel typing"): default pig (vein open), FP/scan,
success, target found and typing accuracy for pipeline.vessel_typing none / doppler / oracle,
compression and both, and a tilt x PRF sweep. The typing thresholds were read off seeds 1-12;
FIRST (default 13) starts the evaluated seeds past them. Usage (from the repository, after a build):
  tools/scripts/vessel_typing.py compare N oracle|degraded|learned|robot [FIRST]
    (robot: the MuJoCo sweep with exact masks, pressing 3 mm every 1.5 s for compression)
  tools/scripts/vessel_typing.py sweep N [FIRST]
  --set KEY=VALUE (repeatable, anywhere): added to every run, e.g. pipeline.erosion_vanishing=keep_last;
    runs and outputs then carry a tag made of the settings
  tools/scripts/vessel_typing_figure.py out/studies/vessel_typing/sweep.json docs/figures/doppler_tilt_prf.png
Runs go to out/studies/vessel_typing/runs (a finished run is not redone)."""
import itertools, json, os, subprocess, sys
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIFURC = os.environ.get("BIFURC", os.path.join(ROOT, "build/bin/bifurc"))  # BIFURC=path: another build
SCEN = os.path.join(ROOT, "scenarios/pig.yaml")
OUT = os.path.join(ROOT, "out/studies/vessel_typing/runs")

PRESS = ["ultrasound.realism.compression.force_modulation_n=10",
         "ultrasound.realism.compression.force_modulation_period_s=1.5"]

def run(name, sets):
    d = os.path.join(OUT, name)
    if not os.path.exists(os.path.join(d, "result.json")):
        args = ["nice", "-n", "10", BIFURC, "run", SCEN, "--out", d, "--quiet", "--no-figures", "--jobs", "2"]
        for s in sets: args += ["--set", s]
        r = subprocess.run(args, capture_output=True, text=True)
        if r.returncode != 0:
            print(name, r.stderr.strip()[:400], file=sys.stderr); return None
    j = json.load(open(os.path.join(d, "result.json")))
    m = j["metrics"]
    vt = j["pipeline"].get("vessel_typing")
    return dict(fp=m["false_positives"], success=m["success"], found=m["target_found"],
                found5=m["target_found"] and m["target_bifurcation_error_mm"] <= 5,
                covered=m["target_covered"], acc=(vt or {}).get("accuracy"), cov=(vt or {}).get("coverage"),
                frames_s=j["timing_s"].get("frames"), nframes=j["frames"])

def summary(rows):
    rows = [r for r in rows if r]
    n = len(rows)
    out = dict(n=n, fp=sum(r["fp"] for r in rows)/n, success=sum(r["success"] for r in rows)/n,
               found=sum(r["found"] for r in rows)/max(1, sum(r["covered"] for r in rows)),
               found5=sum(r["found5"] for r in rows)/max(1, sum(r["covered"] for r in rows)))
    accs = [r["acc"] for r in rows if r["acc"] is not None]
    if accs: out["acc"] = sum(accs)/len(accs)
    covs = [r["cov"] for r in rows if r["cov"] is not None]
    if covs: out["cov"] = sum(covs)/len(covs)
    return out

EXTRA = []  # --set KEY=VALUE: added to every run

def run_tagged(name, sets):
    return run(TAG + name, sets + EXTRA)

if __name__ == "__main__":
    argv = [sys.argv[0]]
    i = 1
    while i < len(sys.argv):
        if sys.argv[i] == "--set" and i + 1 < len(sys.argv):
            EXTRA.append(sys.argv[i + 1]); i += 2
        else:
            argv.append(sys.argv[i]); i += 1
    sys.argv = argv
    TAG = "".join(e.split(".")[-1].replace("=", "-") + "_" for e in EXTRA)
    what = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    first = int(sys.argv[4] if what == "compare" and len(sys.argv) > 4 else
                sys.argv[3] if what == "sweep" and len(sys.argv) > 3 else 13)
    seeds = range(first, first + n)
    backend = sys.argv[3] if what == "compare" and len(sys.argv) > 3 else "oracle"
    base = ["segmentation.backend=" + backend] if backend not in ("oracle", "robot") else []
    if what == "compare":
        configs = {
            "none_tilt0": ["pipeline.vessel_typing=none"],
            "none_tilt15": ["pipeline.vessel_typing=none", "scan.tilt_deg=15", "ultrasound.doppler.enabled=true"],
            "doppler_tilt15": ["pipeline.vessel_typing=doppler", "scan.tilt_deg=15", "ultrasound.doppler.enabled=true"],
            "oracle_tilt15": ["pipeline.vessel_typing=oracle", "scan.tilt_deg=15", "ultrasound.doppler.enabled=true"],
            # Compression: the straight sweep's force swings by 10 N every 1.5 s (press and release).
            "none_press10": ["pipeline.vessel_typing=none"] + PRESS,
            "compression_press10": ["pipeline.vessel_typing=compression"] + PRESS,
            "both_tilt15_press10": ["pipeline.vessel_typing=both", "scan.tilt_deg=15", "ultrasound.doppler.enabled=true"] + PRESS,
        }
        if backend == "robot":
            press = ["scan.press_depth_mm=3", "scan.press_period_s=1.5"]
            base = ["scan.poses=robot"]
            configs = {
                "none": ["pipeline.vessel_typing=none"],
                "none_press3": ["pipeline.vessel_typing=none"] + press,
                "compression_press3": ["pipeline.vessel_typing=compression"] + press,
                "doppler_tilt15": ["pipeline.vessel_typing=doppler", "scan.tilt_deg=15", "ultrasound.doppler.enabled=true"],
                "both_tilt15_press3": ["pipeline.vessel_typing=both", "scan.tilt_deg=15",
                                       "ultrasound.doppler.enabled=true"] + press,
            }
        res = {}
        for c, sets in configs.items():
            rows = [run_tagged(f"{backend}_{c}_s{s}", base + sets + [f"seed={s}"]) for s in seeds]
            res[c] = summary(rows)
            print(c, json.dumps(res[c]), flush=True)
        json.dump(res, open(os.path.join(OUT, "..", f"compare_{TAG}{backend}_{first}-{first + n - 1}.json"), "w"), indent=1)
    elif what == "sweep":
        res = {}
        for tilt, prf in itertools.product([0, 5, 10, 15, 20, 25], [2000, 3500, 5000, 8000]):
            rows = [run_tagged(f"sweep_t{tilt}_p{prf}_s{s}", ["pipeline.vessel_typing=doppler", f"scan.tilt_deg={tilt}",
                        "ultrasound.doppler.enabled=true", f"ultrasound.doppler.prf_hz={prf}", f"seed={s}"]) for s in seeds]
            res[f"{tilt},{prf}"] = summary(rows)
            print(tilt, prf, json.dumps(res[f"{tilt},{prf}"]), flush=True)
        json.dump(res, open(os.path.join(OUT, "..", f"sweep_{TAG}{first}-{first + n - 1}.json"), "w"), indent=1)
