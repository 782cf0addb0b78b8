#!/usr/bin/env python3
"""The dispersion of a disturbance study against the disturbance's size.

Reads the cases.csv of `vtolsim sweep` runs (studies/turbulence.toml flown with the rigid
body and with the point mass), groups the cases by a grid key (turbulence.w20_mps), and
writes, for each group, the 3-sigma of the terminal errors at start-flare and of the
touchdown figures: a Markdown table on stdout and a figure (PNG and SVG, by gnuplot).

    scripts/disturbance_study.py --key turbulence.w20_mps \
        --runs rigid=runs/turbulence point-mass=runs/turbulence-pm --out docs/turbulence

Only the standard library and gnuplot: nothing to install beyond what vtolsim needs.
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

KT_PER_MPS = 3600.0 / 1852.0
COLUMNS = [  # (cases.csv column, label in the table and the figure, landed cases only)
    ("terminal.dh_m", "δh_{f} [m]", False),
    ("terminal.dvx_mps", "δV_{xf} [m/s]", False),
    ("terminal.dvz_mps", "δV_{zf} [m/s]", False),
    ("touchdown.vz_mps", "touchdown V_{z}, landed [m/s]", True),
    ("touchdown.x_m", "touchdown x, landed [m]", True),
]
OUTCOMES = ["landed", "hard-landing", "crashed"]


def sd(values):
    """The sample standard deviation (n - 1), as vtolsim's stats.json gives it."""
    if len(values) < 2:
        return float("nan")
    mean = sum(values) / len(values)
    return math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))


def groups(path, key):
    """The case rows of cases.csv, by their value of `key`, in increasing order."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or key not in rows[0]:
        sys.exit(f"{path}: no column '{key}'")
    by = {}
    for row in rows:
        by.setdefault(float(row[key]), []).append(row)
    return sorted(by.items())


def summary(rows):
    out = {"n": len(rows)}
    for o in OUTCOMES:
        out[o] = sum(1 for r in rows if r["status"] == o)
    for column, _, landed_only in COLUMNS:
        values = [float(r[column]) for r in rows if r.get(column, "") != "" and
                  (not landed_only or r["status"] == "landed")]
        out[column] = 3 * sd(values)
    out["hard or crashed %"] = 100.0 * (out["hard-landing"] + out["crashed"]) / len(rows)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--key", required=True, help="the grid key to group by")
    p.add_argument("--runs", nargs="+", required=True, metavar="NAME=DIR",
                   help="sweep output directories, each with a name for the legend")
    p.add_argument("--out", required=True, help="directory for the figure")
    p.add_argument("--name", default="three_sigma", help="the figure's file name, no suffix")
    p.add_argument("--title", default="3σ of the dispersion against the turbulence intensity",
                   help="the figure's title")
    args = p.parse_args()
    runs = []
    for spec in args.runs:
        name, _, directory = spec.partition("=")
        if not directory:
            sys.exit(f"--runs wants NAME=DIR, not '{spec}'")
        runs.append((name, [(v, summary(r)) for v, r in
                            groups(os.path.join(directory, "cases.csv"), args.key)]))
    # The table.
    # W20 is shown in knots, as MIL-F-8785C gives it; any other key as it is.
    knots = args.key == "turbulence.w20_mps"
    shown = (lambda v: v * KT_PER_MPS) if knots else (lambda v: v)
    header = ["model", args.key] + (["kt"] if knots else []) + ["n"] + OUTCOMES + [f"3σ {label.replace('{', '').replace('}', '')}" for _, label, _ in COLUMNS]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for name, rows in runs:
        for v, s in rows:
            cells = [name, f"{v:g}"] + ([f"{shown(v):.0f}"] if knots else []) + [str(s["n"])]
            cells += [str(s[o]) for o in OUTCOMES]
            cells += [f"{s[c]:.3f}" for c, _, _ in COLUMNS]
            print("| " + " | ".join(cells) + " |")
    # The figure: one panel per column, one line per run.
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        data = []
        for i, (name, rows) in enumerate(runs):
            path = os.path.join(tmp, f"run{i}.dat")
            with open(path, "w") as f:
                for v, s in rows:
                    f.write(" ".join([f"{shown(v):.9g}"] +
                                     [f"{s[c]:.9g}" for c, _, _ in COLUMNS] +
                                     [f"{s['hard or crashed %']:.9g}"]) + "\n")
            data.append((name, path))
        for terminal, suffix in (("pngcairo size 1200,800 font 'DejaVu Sans,11'", "png"),
                                 ("svg size 1200,800 font 'DejaVu Sans,11' dynamic", "svg")):
            script = [f"set terminal {terminal}",
                      f"set output '{os.path.join(args.out, args.name + '.' + suffix)}'",
                      f"set multiplot layout 2,3 title '{args.title}'",
                      "set grid", "set key top left", "set yrange [0:*]", "set offsets graph 0.1, graph 0.1, 0, 0",
                      "set xlabel " + ("'W_{20} [kt]'" if knots else f"'{args.key}'")]
            if knots:
                script.append("set xtics (15, 30, 45)")
            titles = [f"3σ {label}" for _, label, _ in COLUMNS]
            titles.append("hard landings and crashes [% of cases]")
            for k, title in enumerate(titles):
                script.append(f"set title '{title}'")
                plots = [f"'{path}' using 1:{k + 2} with linespoints lw 2 pt 7 title '{name}'"
                         for name, path in data]
                script.append("plot " + ", ".join(plots))
            script.append("unset multiplot")
            subprocess.run(["gnuplot"], input="\n".join(script) + "\n", text=True, check=True)
    print(f"\nwrote {os.path.join(args.out, args.name)}.png and .svg", file=sys.stderr)


if __name__ == "__main__":
    main()
