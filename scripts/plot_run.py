#!/usr/bin/env python3
"""Pictures of a `demir run` output folder: a Gantt chart of who did what when (gantt.png) and
the robots' paths (trajectories.png). Reads events.jsonl and trajectories.csv (docs/events.md).

    python3 scripts/plot_run.py runs/warmup [--out DIR]
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_events(path):
    events = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                events.append(json.loads(line))
            except json.JSONDecodeError as e:
                sys.exit(f"{path}:{n}: not JSON: {e}")
    return events


def intervals(events):
    """(robot, task, start, end, outcome) for every stretch a robot spent in a task."""
    open_ = {}  # (robot, task) -> start
    out = []
    end_time = max((e.get("t", 0.0) for e in events), default=0.0)
    for e in events:
        kind, t, task = e.get("type"), e.get("t", 0.0), e.get("task")
        robots = e.get("robots", [])
        if kind == "task_started":
            for r in robots:
                open_[(r, task)] = t
        elif kind in ("task_achieved", "task_stopped", "task_failed"):
            for r in robots:
                start = open_.pop((r, task), None)
                if start is not None:
                    out.append((r, task, start, t, kind))
        elif kind == "robot_failed":
            for r in robots:
                for key in [k for k in open_ if k[0] == r]:
                    out.append((r, key[1], open_.pop(key), t, "robot_failed"))
    for (r, task), start in open_.items():
        out.append((r, task, start, end_time, "unfinished"))
    return out


def gantt(events, path):
    spans = intervals(events)
    robots = sorted({s[0] for s in spans} | {r for e in events for r in e.get("robots", [])})
    if not robots:
        return False
    row = {r: i for i, r in enumerate(robots)}
    colours = {"task_achieved": "tab:green", "task_stopped": "tab:orange", "task_failed": "tab:red",
               "robot_failed": "tab:gray", "unfinished": "tab:purple"}
    fig, ax = plt.subplots(figsize=(10, 0.5 * len(robots) + 1.5))
    for r, task, start, end, outcome in spans:
        ax.barh(row[r], max(end - start, 1e-3), left=start, color=colours[outcome], edgecolor="black", linewidth=0.4)
        ax.text(start + (end - start) / 2, row[r], task, ha="center", va="center", fontsize=7)
    for e in events:
        if e.get("type") == "robot_failed":
            for r in e.get("robots", []):
                ax.plot(e["t"], row[r], "kx")
    ax.set_xlim(left=0)
    ax.set_yticks(range(len(robots)), robots)
    ax.set_xlabel("simulated time (s)")
    ax.set_title("who executed what (green achieved, orange stopped, red failed)")
    ax.invert_yaxis()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def trajectories(path_csv, path_png):
    paths = {}
    with open(path_csv) as f:
        for row in csv.DictReader(f):
            paths.setdefault(row["robot"], ([], []))
            paths[row["robot"]][0].append(float(row["x"]))
            paths[row["robot"]][1].append(float(row["y"]))
    if not paths:
        return False
    fig, ax = plt.subplots(figsize=(6, 6))
    for robot, (xs, ys) in sorted(paths.items()):
        ax.plot(xs, ys, label=robot, linewidth=1)
        ax.plot(xs[0], ys[0], "o", markersize=4, color=ax.lines[-1].get_color())
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(fontsize=7, loc="best")
    ax.set_title("robot paths (dots: starts)")
    fig.tight_layout()
    fig.savefig(path_png, dpi=120)
    plt.close(fig)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--out", help="where to write the PNGs (default: the run folder)")
    args = ap.parse_args()
    out = args.out or args.run_dir
    os.makedirs(out, exist_ok=True)
    ev = os.path.join(args.run_dir, "events.jsonl")
    if not os.path.exists(ev):
        sys.exit(f"{ev}: no such file (is {args.run_dir} a `demir run --out` folder?)")
    wrote = []
    if gantt(read_events(ev), os.path.join(out, "gantt.png")):
        wrote.append("gantt.png")
    tr = os.path.join(args.run_dir, "trajectories.csv")
    if os.path.exists(tr) and trajectories(tr, os.path.join(out, "trajectories.png")):
        wrote.append("trajectories.png")
    print(f"wrote {', '.join(wrote) or 'nothing'} in {out}")


if __name__ == "__main__":
    main()
