#!/usr/bin/env python3
"""Pictures of a `demir bench psplib --csv FILE` result: the distribution of deviations from the
proven optimum per policy, and each run's wall time against its team size (the n^2 of the
heartbeat traffic shows there).

    python3 scripts/plot_psplib.py bench.csv DIR_OF_SM_FILES [--out docs/img]
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def team_size(sm_path):
    """Robots of the converted team: the sum of the renewable capacities (docs/psplib.md)."""
    with open(sm_path) as f:
        lines = f.read().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("RESOURCEAVAILABILITIES"):
            return sum(int(x) for x in lines[i + 2].split())
    raise ValueError(f"{sm_path}: no RESOURCEAVAILABILITIES section")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("instances", help="folder of the .sm files the benchmark ran")
    ap.add_argument("--out", default=".")
    a = ap.parse_args()
    with open(a.csv) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{a.csv}: no rows")
    os.makedirs(a.out, exist_ok=True)
    policies = sorted({r["policy"] for r in rows})

    fig, ax = plt.subplots(figsize=(7, 4))
    for p in policies:
        dev = [100 * float(r["deviation"]) for r in rows if r["policy"] == p and r["achieved"] == "1"]
        ax.hist(dev, bins=40, alpha=0.5, label=f"{p} ({len(dev)} achieved, mean {sum(dev) / len(dev):.2f} %)")
    ax.set_xlabel("makespan above the proven optimum (%)")
    ax.set_ylabel("instances")
    ax.set_title("PSPLIB j30: deviation from the optimum")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "psplib_j30_deviation.png"), dpi=110)

    fig, ax = plt.subplots(figsize=(7, 4))
    for p in policies:
        xs, ys = [], []
        for r in rows:
            if r["policy"] != p:
                continue
            xs.append(team_size(os.path.join(a.instances, r["instance"] + ".sm")))
            ys.append(1000 * float(r["wall_s"]))
        ax.scatter(xs, ys, s=8, alpha=0.6, label=p)
    ax.set_xlabel("robots in the team")
    ax.set_ylabel("wall time of the run (ms)")
    ax.set_title("PSPLIB j30: run time against team size")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "psplib_j30_wall_time.png"), dpi=110)
    print(f"wrote psplib_j30_deviation.png, psplib_j30_wall_time.png in {a.out}")


if __name__ == "__main__":
    main()
