#!/usr/bin/env python3
"""The picture of a `demir campaign` (docs/reliability.md): per condition (world/radio/failures),
runs, achievable and achieved missions, and runs with violations. Reads summary.json.

    python3 scripts/plot_campaign.py campaign/summary.json --out docs/img/campaign.png
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summary")
    ap.add_argument("--out", default="campaign.png")
    args = ap.parse_args()
    try:
        with open(args.summary) as f:
            s = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"{args.summary}: {e}")
    rows = s.get("conditions", [])
    if not rows:
        sys.exit(f"{args.summary}: no conditions (is it a demir campaign summary.json?)")
    names = [r["condition"] for r in rows]
    y = range(len(rows))
    h = 0.27
    fig, ax = plt.subplots(figsize=(9, 0.32 * len(rows) + 1.8))
    ax.barh([i - h for i in y], [r["runs"] for r in rows], h, color="lightgray", edgecolor="black", linewidth=0.4,
            label="runs")
    ax.barh(list(y), [r["achievable"] for r in rows], h, color="tab:blue", label="achievable (oracle)")
    ax.barh([i + h for i in y], [r["achieved"] for r in rows], h, color="tab:green", label="achieved")
    for i, r in enumerate(rows):
        if r["runs_with_violations"]:
            ax.text(r["runs"], i - h, f"  {r['runs_with_violations']} violating", va="center", fontsize=7,
                    color="tab:red")
    ax.set_yticks(list(y), names, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("runs")
    ax.set_title(f"demir campaign, seed {s.get('campaign_seed')}: {s.get('runs')} runs, "
                 f"{s.get('runs_with_violations')} with violations")
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    plt.close(fig)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
