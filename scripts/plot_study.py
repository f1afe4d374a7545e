#!/usr/bin/env python3
"""Figures of the vision-benefit study (docs/STUDY.md) from a merged sweep table.

    python3 scripts/plot_study.py out/study/table.json --out docs/images/study

reads the table `viscon sweep merge` writes (viscon-sweep-table/1) of a sweep over
uncertainty.control_cone_deg, uncertainty.visual_px and, optionally,
uncertainty.position_sensing_goal_fraction, with the sensings vision + force
(force+position+vision) and force only (force+position), and writes PNG and SVG of:

  solved_vs_cone     the fraction of cases with a plan found against theta, per sensing
                     (and per epsilon when the table has several);
  steps_vs_cone      the mean number of steps against theta, over the cases both sensings
                     solved (so that the two means count the same scenes);
  area_vs_visual_px  the median first-preimage area against visual_px, per theta, for
                     vision + force; force only (which does not use the camera) dashed;
  success_vs_cone    the model-world success rate at x1 and x2 the error bounds against
                     theta, per sensing, over found plans.

Prints the numbers behind each figure as tables (Markdown). Needs python3-matplotlib.
"""

import argparse
import json
import statistics
import sys
from collections import defaultdict
from pathlib import Path

CONE = "uncertainty.control_cone_deg"
VPX = "uncertainty.visual_px"
EPS = "uncertainty.position_sensing_goal_fraction"
VISION, FORCE = "force+position+vision", "force+position"
LABEL = {VISION: "vision + force", FORCE: "force only"}
STYLE = {VISION: dict(color="#1f77b4", marker="o"), FORCE: dict(color="#d62728", marker="s")}


def load(path):
    table = json.loads(Path(path).read_text())
    if table.get("format") != "viscon-sweep-table/1":
        sys.exit(f"{path}: not a viscon-sweep-table/1 file")
    rows = table["rows"]
    for key in (CONE, VPX):
        if not rows or key not in rows[0]:
            sys.exit(f"{path}: the sweep has no grid key {key}")
    return table, rows


def scene_key(r):
    """A case without its sensing: the pairs of vision + force and force only."""
    return (r["file"], r[CONE], r[VPX], r.get(EPS))


def solved(rows, out, plt):
    cones = sorted({r[CONE] for r in rows})
    epss = sorted({r.get(EPS) for r in rows}, key=lambda e: -1 if e is None else e)
    fig, ax = plt.subplots(figsize=(6, 4))
    print("\n| theta (deg) | " + " | ".join(
        f"{LABEL[s]}{'' if e is None else f', eps {e}'}" for s in (VISION, FORCE) for e in epss)
          + " |\n|---|" + "---|" * (2 * len(epss)))
    lines = defaultdict(list)
    for c in cones:
        cells = []
        for s in (VISION, FORCE):
            for e in epss:
                sel = [r for r in rows if r[CONE] == c and r["sensing"] == s and r.get(EPS) == e]
                f = sum(r["status"] == "found" for r in sel) / len(sel) if sel else float("nan")
                lines[(s, e)].append(f)
                cells.append(f"{f:.2f} ({len(sel)})")
        print(f"| {c} | " + " | ".join(cells) + " |")
    for (s, e), ys in lines.items():
        dashed = len(epss) > 1 and e != epss[0]
        ax.plot(cones, ys, label=LABEL[s] + ("" if e is None else f", ε = {e:g} × goal length"),
                linestyle="--" if dashed else "-", **STYLE[s])
    ax.set(xlabel="control cone θ (degrees)", ylabel="fraction of cases solved",
           ylim=(-0.02, 1.02), title="Plans found as the control error grows")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out / "solved_vs_cone")


def steps(rows, out, plt):
    by = defaultdict(dict)
    for r in rows:
        if r["status"] == "found":
            by[scene_key(r)][r["sensing"]] = r["steps"]
    both = {k: v for k, v in by.items() if VISION in v and FORCE in v}
    cones = sorted({k[1] for k in both})
    fig, ax = plt.subplots(figsize=(6, 4))
    print("\n| theta (deg) | cases both solved | mean steps, vision + force | mean steps, force only |"
          "\n|---|---|---|---|")
    means = {VISION: [], FORCE: []}
    for c in cones:
        sel = [v for k, v in both.items() if k[1] == c]
        for s in means:
            means[s].append(statistics.mean(v[s] for v in sel))
        print(f"| {c} | {len(sel)} | {means[VISION][-1]:.2f} | {means[FORCE][-1]:.2f} |")
    for s, ys in means.items():
        ax.plot(cones, ys, label=LABEL[s], **STYLE[s])
    ax.set(xlabel="control cone θ (degrees)", ylabel="mean steps (cases both solved)",
           title="Plan length as the control error grows")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out / "steps_vs_cone")


def area(rows, out, plt):
    vpxs = sorted({r[VPX] for r in rows})
    cones = sorted({r[CONE] for r in rows})
    fig, ax = plt.subplots(figsize=(6, 4))
    cmap = plt.get_cmap("viridis")
    print("\n| theta (deg) | sensing | " + " | ".join(f"visual_px {v}" for v in vpxs) +
          " |\n|---|---|" + "---|" * len(vpxs))
    for i, c in enumerate(cones):
        colour = cmap(i / max(1, len(cones) - 1))
        for s in (VISION, FORCE):
            ys = []
            for v in vpxs:
                sel = [r["first_preimage_size"] for r in rows if r[CONE] == c and r[VPX] == v
                       and r["sensing"] == s and r["status"] == "found"]
                ys.append(statistics.median(sel) if sel else float("nan"))
            print(f"| {c} | {LABEL[s]} | " + " | ".join(f"{y:.3g}" for y in ys) + " |")
            ax.plot(vpxs, ys, color=colour, marker="o" if s == VISION else None,
                    linestyle="-" if s == VISION else ":",
                    label=f"θ = {c}°" if s == VISION else None)
    ax.set(xscale="log", xlabel="visual_px (image localisation, pixels)",
           ylabel="median first-preimage area (m²)",
           title="Preimage area against visual resolution\n(solid: vision + force; dotted: force only)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, ncol=2)
    save(fig, out / "area_vs_visual_px")


def success(rows, out, plt):
    cones = sorted({r[CONE] for r in rows})
    fig, ax = plt.subplots(figsize=(6, 4))
    print("\n| theta (deg) | sensing | found | success x1 | success x2 |\n|---|---|---|---|---|")
    for s in (VISION, FORCE):
        for k, dashed in (("1", False), ("2", True)):
            ys = []
            for c in cones:
                sel = [r for r in rows if r[CONE] == c and r["sensing"] == s and
                       r.get(f"trials_x{k}")]
                n = sum(r[f"trials_x{k}"] for r in sel)
                ys.append(sum(r[f"successes_x{k}"] for r in sel) / n if n else float("nan"))
            ax.plot(cones, ys, linestyle="--" if dashed else "-", label=f"{LABEL[s]}, ×{k}",
                    **STYLE[s])
            if k == "1":
                x1 = ys
            else:
                for c, a, b in zip(cones, x1, ys):
                    found = sum(1 for r in rows if r[CONE] == c and r["sensing"] == s
                                and r["status"] == "found")
                    print(f"| {c} | {LABEL[s]} | {found} | {a:.4f} | {b:.4f} |")
    ax.set(xlabel="control cone θ (degrees)", ylabel="model-world success rate",
           ylim=(-0.02, 1.02), title="Trials of found plans: errors ×1 (solid) and ×2 (dashed)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out / "success_vs_cone")


def save(fig, stem):
    fig.tight_layout()
    fig.savefig(f"{stem}.png", dpi=120)
    fig.savefig(f"{stem}.svg")
    print(f"\nwrote {stem}.png and {stem}.svg")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table", help="table.json of `viscon sweep merge`")
    ap.add_argument("--out", default=".", help="folder of the figures")
    args = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams["svg.hashsalt"] = "viscon"  # the same SVG for the same table
    table, rows = load(args.table)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"sweep {table['sweep']}: {len(rows)} cases")
    for figure in (solved, steps, area, success):
        figure(rows, out, plt)
    return 0


if __name__ == "__main__":
    sys.exit(main())
