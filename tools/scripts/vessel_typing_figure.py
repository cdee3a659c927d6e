#!/usr/bin/env python3
"""Tilt x PRF heatmaps of Doppler vessel typing (docs/results.md, "Vessel typing"), drawn by
gnuplot (Debian's gnuplot-nox, as the run figures): success rate, typing accuracy (unknown counted
wrong) and accuracy among the typed tracks, each cell labelled with its value.
Usage: tools/scripts/vessel_typing_figure.py SWEEP.json OUT.png
SWEEP.json is what `tools/scripts/vessel_typing.py sweep N [FIRST]` writes, sweep_FIRST-LAST.json
(docs/figures/doppler_tilt_prf.json holds the one the docs show); the title names its seeds."""
import json, os, re, subprocess, sys, tempfile

TILTS = [0, 5, 10, 15, 20, 25]
PRFS = [2000, 3500, 5000, 8000]
PANELS = [("success rate", lambda r: r["success"]),
          ("typing accuracy (unknown = wrong)", lambda r: r.get("acc") or 0.0),
          ("accuracy among typed tracks", lambda r: (r.get("acc") or 0.0) / r["cov"] if r.get("cov") else 0.0)]


def main():
    res = json.load(open(sys.argv[1]))
    out = os.path.abspath(sys.argv[2])
    m = re.search(r"(\d+)-(\d+)\.json$", sys.argv[1])
    seeds = f"seeds {m.group(1)}-{m.group(2)}" if m else f"{next(iter(res.values()))['n']} seeds"
    with tempfile.TemporaryDirectory() as tmp:
        gp = ["set terminal pngcairo size 1500,520 font 'DejaVu Sans,11'",
              f"set output '{out}'",
              "set multiplot layout 1,3 title 'Doppler vessel typing over probe tilt and PRF (default pig, " + seeds + ", exact masks)'",
              "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')",
              "set cbrange [0:1]", "unset key",
              "set xlabel 'PRF (kHz)'", "set ylabel 'heel-toe tilt (deg)'",
              "set xrange [-0.5:%g]" % (len(PRFS) - 0.5), "set yrange [-0.5:%g]" % (len(TILTS) - 0.5),
              "set xtics (" + ", ".join(f"'{p / 1000:g}' {i}" for i, p in enumerate(PRFS)) + ")",
              "set ytics (" + ", ".join(f"'{t}' {i}" for i, t in enumerate(TILTS)) + ")"]
        for k, (title, f) in enumerate(PANELS):
            data = os.path.join(tmp, f"panel{k}.dat")
            with open(data, "w") as d:
                for i, t in enumerate(TILTS):
                    for j, p in enumerate(PRFS):
                        d.write(f"{j} {i} {f(res[f'{t},{p}']):.4f}\n")
                    d.write("\n")
            gp += [f"set title '{title}'",
                   f"plot '{data}' using 1:2:3 with image, "
                   f"'' using 1:2:(sprintf('%.2f', $3)):($3 > 0.55 ? 0 : 0xffffff) with labels tc rgb variable"]
        gp.append("unset multiplot")
        script = os.path.join(tmp, "figure.gp")
        open(script, "w").write("\n".join(gp) + "\n")
        subprocess.run(["gnuplot", script], check=True)


if __name__ == "__main__":
    main()
