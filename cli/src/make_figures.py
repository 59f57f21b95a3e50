#!/usr/bin/env python3
"""Figures and figures.html for a trajbench result folder.

usage: make_figures.py RESULT_DIR [--out DIR] [--formats png,svg]

Reads only files: RESULT_DIR/manifest.json and trials.jsonl (the results), and from the
output folder (default RESULT_DIR) report.json and convergence.csv (`trajbench report`) and
export/ (the tasks' cell sets and best trajectories, `trajbench report --figures`). Writes
OUT/figures/*.png and *.svg and OUT/figures.html (the figures with the tables, a static page
for papers; `trajbench report` writes the interactive OUT/report.html). `trajbench report DIR --figures` runs it;
run it yourself to restyle the figures. Needs matplotlib and numpy (Debian's
python3-matplotlib) and nothing else. The output is deterministic: the same inputs give the
same bytes.
"""

import argparse
import csv
import gzip
import html
import json
import math
import pathlib
import re
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.patches
    import matplotlib.pyplot as plt
    import matplotlib.ticker
    import numpy as np
    from matplotlib.colors import ListedColormap
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
except ImportError as missing:
    sys.exit(
        f"make_figures.py: {missing.name} is not installed for {sys.executable}.\n"
        "Install Debian's python3-matplotlib (sudo apt-get install python3-matplotlib) and run "
        "this script with /usr/bin/python3, or set TRAJBENCH_PYTHON for trajbench."
    )

STYLE = {
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.fontsize": 8,
    "legend.framealpha": 0.9,
    "svg.hashsalt": "trajbench",  # fixed ids: the same inputs give the same SVG
    "svg.fonttype": "none",  # text stays text: editable, and smaller
}
# Colours of the algorithms, in the spec's order, the same in every figure (Okabe-Ito, then
# matplotlib's tab10 for more than eight).
PALETTE = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#F0E442",
           "#000000"]
# Cell sets: outside the workspace, free, and the obstacle's image.
BLOCKED_COLOUR = "#bdbdbd"
FREE_COLOUR = "#ffffff"
OBSTACLE_COLOUR = "#c0504d"
START_STYLE = dict(marker="o", color="#1a9850", markersize=9, markeredgecolor="black", zorder=6)
END_STYLE = dict(marker="*", color="#d73027", markersize=14, markeredgecolor="black", zorder=6)
METADATA = {"png": {"Software": None}, "svg": {"Date": None}}


def read_json(path):
    """Parses a JSON file."""
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def trials_path(result_dir):
    """trials.jsonl, or the gzip'd trials.jsonl.gz of an archived folder."""
    plain = result_dir / "trials.jsonl"
    packed = result_dir / "trials.jsonl.gz"
    return packed if not plain.is_file() and packed.is_file() else plain


def read_trials(path):
    """The trial records of trials.jsonl, skipping a last line cut short by a killed run."""
    trials = []
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt", encoding="utf-8") as f:
        for line in f:
            if line.endswith("\n") and line.strip():
                trials.append(json.loads(line))
    return trials


def read_convergence(path):
    """convergence.csv as {(problem, algorithm): arrays of evaluations, median, q1, q3}."""
    series = {}
    with open(path, encoding="utf-8", newline="") as f:
        for row in csv.DictReader(f):
            key = (row["problem"], row["algorithm"])
            series.setdefault(key, []).append(
                [float(row[k]) for k in ("evaluations", "median", "q1", "q3")])
    return {key: np.array(rows) for key, rows in series.items()}


def slug(label):
    """A label as a file name: letters, digits, '.', '_' and '-' kept, the rest '_'."""
    name = "".join(c if c.isalnum() or c in "._-" else "_" for c in label)
    return name if name.strip(".") else "_" + name


def algorithm_colours(algorithms):
    """Colour per algorithm label, by its position in the spec."""
    extra = plt.get_cmap("tab10").colors
    return {a: PALETTE[i] if i < len(PALETTE) else extra[i % len(extra)]
            for i, a in enumerate(algorithms)}


def save(fig, out_dir, name, formats):
    """Writes `fig` as OUT_DIR/NAME.FORMAT for each format; returns the paths."""
    paths = []
    for fmt in formats:
        path = out_dir / f"{name}.{fmt}"
        fig.savefig(path, format=fmt, metadata=METADATA.get(fmt), bbox_inches="tight")
        paths.append(path)
    plt.close(fig)
    return paths


def unit_of(manifest, label):
    """The unit of a problem's cost, from its parameters in the manifest (empty if unknown)."""
    info = manifest.get("problem_info", {}).get(label, {})
    for p in info.get("parameters", []):
        if p.get("name") in ("start", "end") and p.get("unit"):
            return p["unit"]
    return ""


def cost_label(unit):
    """The y-axis label of a cost; a trajectory's F' is in its coordinates' unit."""
    return f"F' (penalised cost, {unit})" if unit else "f (cost)"


def wants_log(values, ratio=30):
    """Whether positive values spread widely enough (max / min > ratio) to read better on a
    log axis."""
    values = [v for v in values if math.isfinite(v)]
    return bool(values) and min(values) > 0 and max(values) / min(values) > ratio


def log_y(ax):
    """A log y axis with plain numbers at 1, 2 and 5 times the powers of ten."""
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(matplotlib.ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())


REFERENCE_SOURCES = {"reference": "reference UB", "best_known": "best known",
                     "best_found": "best found"}


def reference_line(ax, problem):
    """Marks the problem's reference value (the UB of its certified reference, its best-known
    value, or the best found by any trial)."""
    value = problem.get("reference_value")
    if value is None:
        return
    source = REFERENCE_SOURCES.get(problem.get("reference_source"), "best found")
    ax.axhline(value, color="black", linestyle="--", linewidth=1, zorder=1,
               label=f"{source}: {value:.6g}")


def plot_convergence(label, algorithms, series, problem, unit, colours):
    """Best-so-far against evaluations: median line and interquartile band per algorithm."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    values = []
    for algorithm in algorithms:
        data = series.get((label, algorithm))
        if data is None:
            continue
        finite = np.isfinite(data[:, 1])
        data = data[finite]
        if not len(data):
            continue
        colour = colours[algorithm]
        ax.plot(data[:, 0], data[:, 1], color=colour, linewidth=1.8, label=algorithm,
                drawstyle="steps-post")
        low, high = data[:, 2], np.where(np.isfinite(data[:, 3]), data[:, 3], np.nan)
        ax.fill_between(data[:, 0], low, high, color=colour, alpha=0.18, linewidth=0,
                        step="post")
        values.extend(data[:, 1].tolist())
    reference_line(ax, problem)
    if problem.get("reference_value") is not None:
        values.append(problem["reference_value"])
    ax.set_xscale("log")
    if wants_log(values, ratio=10):
        log_y(ax)
    ax.set_xlabel("evaluations (log scale)")
    ax.set_ylabel(f"best so far, {cost_label(unit)}")
    ax.set_title(f"{label}: convergence (median and interquartile range over trials)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    return fig


def plot_final(label, algorithms, trials, problem, unit, colours):
    """Every trial's final best value per algorithm: a box plot with the trials on top."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    samples, names, missing = [], [], 0
    for algorithm in algorithms:
        mine = [t for t in trials if t["problem"] == label and t["algorithm"] == algorithm]
        if not mine:
            continue
        missing += sum(1 for t in mine if t["best_value"] is None)
        samples.append([t for t in mine if t["best_value"] is not None])
        names.append(algorithm)
    positions = np.arange(1, len(names) + 1)
    ax.boxplot([[t["best_value"] for t in s] or [np.nan] for s in samples], positions=positions,
               widths=0.55, showfliers=False, medianprops=dict(color="black"))
    all_values = []
    for k, (sample, name) in enumerate(zip(samples, names)):
        # A fixed jitter from the trial index keeps the figure deterministic.
        for t in sample:
            x = positions[k] + 0.32 * (((t["trial"] * 0.6180339887) % 1.0) - 0.5)
            filled = t.get("feasible", True)
            ax.plot(x, t["best_value"], marker="o", markersize=4.5, linestyle="none",
                    color=colours[name], markerfacecolor=colours[name] if filled else "none",
                    alpha=0.85, zorder=3)
            all_values.append(t["best_value"])
    reference_line(ax, problem)
    if wants_log(all_values):
        log_y(ax)
    ax.set_xticks(positions, names)
    ax.set_xlabel("algorithm")
    ax.set_ylabel(f"final best value, {cost_label(unit)}")
    title = f"{label}: final values of every trial"
    if missing:
        title += f" ({missing} trial(s) without a value left out)"
    ax.set_title(title)
    handles = [Line2D([], [], marker="o", linestyle="none", color="grey", label="feasible"),
               Line2D([], [], marker="o", linestyle="none", color="grey",
                      markerfacecolor="none", label="infeasible")]
    handles += ax.get_legend_handles_labels()[0]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    return fig


def read_grid(path):
    """A cell set exported by trajbench: (members as a bool array indexed [i0, i1(, i2)],
    lower corner, resolution), from its runs of the linear index (axis 0 fastest)."""
    grid = read_json(path)
    size = grid["size"]
    total = int(np.prod(size))
    change = np.zeros(total + 1, dtype=np.int32)
    runs = np.array(grid["runs"], dtype=np.int64).reshape(-1, 2)
    np.add.at(change, runs[:, 0], 1)
    np.add.at(change, runs[:, 1], -1)
    members = np.cumsum(change[:-1]) > 0
    # Linear index i0 + s0 (i1 + s1 i2): C order over reversed axes, then transposed.
    members = members.reshape(size[::-1]).transpose()
    lower = [-o for o in grid["offset"]]
    return members, np.array(lower, dtype=float), np.array(grid["resolution"], dtype=float)


def extent(lower, resolution, shape, axes):
    """imshow's extent for the plane of grid axes (horizontal, vertical)."""
    h, v = axes
    return [lower[h], lower[h] + resolution[h] * shape[h],
            lower[v], lower[v] + resolution[v] * shape[v]]


def draw_cells(ax, free, obstacle, ext):
    """A 2D cell set: free cells white, the rest grey, the obstacle's image red.

    `free` and `obstacle` are indexed [horizontal, vertical]."""
    codes = np.where(free, 1, 0)
    if obstacle is not None:
        codes = np.where(obstacle, 2, codes)
    cmap = ListedColormap([BLOCKED_COLOUR, FREE_COLOUR, OBSTACLE_COLOUR])
    ax.imshow(codes.T, origin="lower", extent=ext, cmap=cmap, vmin=0, vmax=2,
              interpolation="nearest", aspect="equal")


def cell_legend(obstacle_name):
    """Legend patches for draw_cells."""
    handles = [Patch(facecolor=FREE_COLOUR, edgecolor="black", linewidth=0.5, label="free"),
               Patch(facecolor=BLOCKED_COLOUR, label="blocked (not in the workspace)")]
    if obstacle_name:
        handles.append(Patch(facecolor=OBSTACLE_COLOUR, label=obstacle_name))
    return handles


def load_task(export_dir):
    """task.json, the best trajectories (best.json with each trajectory's vertices) and the
    grids by name."""
    task = read_json(export_dir / "task.json")
    best = read_json(export_dir / "best.json")
    for entry in best:
        entry["vertices"] = np.array(read_json(export_dir / entry["file"])["vertices"], float)
    grids = {g["name"]: export_dir / g["file"] for g in task["grids"]}
    reference_file = export_dir / "reference.json"  # the certified reference's UB trajectory
    if reference_file.exists():
        reference = read_json(reference_file)
        reference["vertices"] = np.array(read_json(export_dir / reference["file"])["vertices"],
                                         float)
        task["reference_trajectory"] = reference
    return task, best, grids


REFERENCE_STYLE = dict(color="black", linestyle="--", linewidth=1.4, marker="x", markersize=4,
                       zorder=6)


def reference_label(reference):
    """Legend text of the reference (UB) trajectory."""
    return f"reference (UB, F' = {reference['ub']:.4f})"


def trajectory_label(entry):
    """Legend text of a best trajectory."""
    state = "" if entry["feasible"] else ", infeasible"
    return f"{entry['algorithm']} (trial {entry['trial']}, F' = {entry['best_value']:.2f}{state})"


def plot_trajectories_2d(label, task, best, grids, colours):
    """The workspace cells with start, end and each algorithm's best trajectory."""
    workspace = task["workspace_grid"].removesuffix(".json")
    free, lower, resolution = read_grid(grids[workspace])
    obstacle = read_grid(grids["C_theta"])[0] if "C_theta" in grids else None
    fig, ax = plt.subplots(figsize=(6.6, 6.2))
    draw_cells(ax, free, obstacle, extent(lower, resolution, free.shape, (0, 1)))
    handles = cell_legend("obstacle's image" if obstacle is not None else None)
    for entry in best:
        v = entry["vertices"]
        line, = ax.plot(v[:, 0], v[:, 1], color=colours[entry["algorithm"]], linewidth=1.8,
                        marker="o", markersize=3.5, label=trajectory_label(entry), zorder=5,
                        linestyle="-" if entry["feasible"] else ":")
        handles.append(line)
    reference = task.get("reference_trajectory")
    if reference:
        v = reference["vertices"]
        line, = ax.plot(v[:, 0], v[:, 1], label=reference_label(reference), **REFERENCE_STYLE)
        handles.append(line)
    ax.plot(*task["start"], **START_STYLE)
    ax.plot(*task["end"], **END_STYLE)
    handles += [Line2D([], [], linestyle="none", label="start", **START_STYLE),
                Line2D([], [], linestyle="none", label="end", **END_STYLE)]
    unit = task["unit"]
    names = axis_names(task)
    ax.set_xlabel(f"{names[0]} ({unit})")
    ax.set_ylabel(f"{names[1]} ({unit})")
    ax.grid(False)
    ax.set_title(f"{label}: each algorithm's best trajectory over the workspace")
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    return fig


def axis_names(task):
    """Names of the task's coordinates."""
    if task["unit"] == "deg":
        if task["space_dimension"] == 3:
            return ["theta1", "theta2", "theta3"]
        return ["theta2", "theta3"]  # delta2d: the slice theta1 = const
    return ["x", "y", "z"][: task["space_dimension"]]


def mixed_projection(free, obstacle, depth):
    """An RGB image of a 3D cell set projected along axis `depth`, indexed [vertical,
    horizontal]: each pixel mixes the free, obstacle's-image and blocked colours in the shares
    of the cells along the projected axis."""
    share_free = free.mean(axis=depth)
    share_obstacle = obstacle.mean(axis=depth) if obstacle is not None else 0 * share_free
    share_blocked = 1.0 - share_free - share_obstacle
    colours = [np.array(matplotlib.colors.to_rgb(c))
               for c in (FREE_COLOUR, OBSTACLE_COLOUR, BLOCKED_COLOUR)]
    rgb = sum(share[..., None] * colour for share, colour in
              zip((share_free, share_obstacle, share_blocked), colours))
    return np.clip(rgb, 0, 1).transpose(1, 0, 2)


def plot_trajectories_3d(label, task, best, grids, colours):
    """Projections of the best joint-space trajectories over A_theta and the obstacle's image,
    each pixel coloured by the shares of free, obstacle's-image and blocked cells along the
    third angle."""
    free, lower, resolution = read_grid(grids["A_theta"])
    obstacle = read_grid(grids["C_theta"])[0] if "C_theta" in grids else None
    names = axis_names(task)
    fig, axes = plt.subplots(1, 3, figsize=(13, 5.4))
    for ax, (h, v) in zip(axes, [(0, 1), (0, 2), (1, 2)]):
        depth = 3 - h - v
        ax.imshow(mixed_projection(free, obstacle, depth), origin="lower",
                  extent=extent(lower, resolution, free.shape, (h, v)),
                  interpolation="nearest", aspect="equal")
        for entry in best:
            vert = entry["vertices"]
            ax.plot(vert[:, h], vert[:, v], color=colours[entry["algorithm"]], linewidth=1.6,
                    marker="o", markersize=3, zorder=5,
                    linestyle="-" if entry["feasible"] else ":")
        if task.get("reference_trajectory"):
            vert = task["reference_trajectory"]["vertices"]
            ax.plot(vert[:, h], vert[:, v], **REFERENCE_STYLE)
        ax.plot(task["start"][h], task["start"][v], **START_STYLE)
        ax.plot(task["end"][h], task["end"][v], **END_STYLE)
        ax.set_xlabel(f"{names[h]} (deg)")
        ax.set_ylabel(f"{names[v]} (deg)")
        ax.set_title(f"projection on ({names[h]}, {names[v]})")
        ax.grid(False)
    handles = [Line2D([], [], color=colours[e["algorithm"]], marker="o", markersize=3,
                      linestyle="-" if e["feasible"] else ":", label=trajectory_label(e))
               for e in best]
    if task.get("reference_trajectory"):
        handles.append(Line2D([], [], label=reference_label(task["reference_trajectory"]),
                              **REFERENCE_STYLE))
    handles += [Patch(facecolor=FREE_COLOUR, edgecolor="black", linewidth=0.5,
                      label="free (A_theta)"),
                Patch(facecolor=OBSTACLE_COLOUR, label="obstacle's image"),
                Patch(facecolor=BLOCKED_COLOUR, label="blocked (no configuration)"),
                Line2D([], [], linestyle="none", label="start", **START_STYLE),
                Line2D([], [], linestyle="none", label="end", **END_STYLE)]
    fig.suptitle(f"{label}: each algorithm's best trajectory in joint space, projected "
                 "(colours mix the cells along the third angle)")
    fig.tight_layout(rect=(0, 0.16, 1, 1))
    fig.legend(handles=handles, loc="lower center", ncol=4, bbox_to_anchor=(0.5, 0.0))
    return fig


def obstacle_box(task):
    """The obstacle C (mm) as [[x0, y0, z0], [x1, y1, z1]] from the task's parameters
    ("[x0, x1] x [y0, y1] x [z0, z1]"), or None."""
    for p in task.get("parameters", []):
        if p["name"] == "obstacle":
            numbers = [float(n) for n in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", p["value"])]
            if len(numbers) == 6:
                return [numbers[0::2], numbers[1::2]]
    return None


def plot_workspace(label, task, grids):
    """A_P and the obstacle C in slices through C's centre, and A_theta with the obstacle's
    image: the task's slice in 2D, the slices theta_k = 0 in 3D."""
    reachable, lower, resolution = read_grid(grids["A_P"])
    free_out = read_grid(grids["A_P_free"])[0]
    in_obstacle = reachable & ~free_out
    if in_obstacle.any():
        centre = np.argwhere(in_obstacle).mean(axis=0).round().astype(int)
    else:
        centre = np.array(reachable.shape) // 2
    joint, j_lower, j_resolution = read_grid(grids["A_theta"])
    j_obstacle = read_grid(grids["C_theta"])[0] if "C_theta" in grids else None
    box = obstacle_box(task)
    if joint.ndim == 2:
        fig, row = plt.subplots(1, 4, figsize=(16, 4.6))
        output_axes, joint_axes = row[:3], row[3:]
    else:
        fig, rows = plt.subplots(2, 3, figsize=(12, 8.4))
        output_axes, joint_axes = rows[0], rows[1]
    names = ["x", "y", "z"]
    for ax, depth in zip(output_axes, [2, 1, 0]):
        h, v = [a for a in range(3) if a != depth]
        index = [slice(None)] * 3
        index[depth] = centre[depth]
        at = lower[depth] + resolution[depth] * (centre[depth] + 0.5)
        draw_cells(ax, reachable[tuple(index)], in_obstacle[tuple(index)],
                   extent(lower, resolution, reachable.shape, (h, v)))
        if box is not None:
            ax.add_patch(matplotlib.patches.Rectangle(
                (box[0][h], box[0][v]), box[1][h] - box[0][h], box[1][v] - box[0][v],
                fill=False, edgecolor="black", linestyle="--", linewidth=1))
        ax.set_xlabel(f"{names[h]} (mm)")
        ax.set_ylabel(f"{names[v]} (mm)")
        ax.set_title(f"A_P, slice {names[depth]} = {at:g} mm")
        ax.grid(False)
    if joint.ndim == 2:
        theta1 = next((p["value"] for p in task.get("parameters", [])
                       if p["name"] == "theta1"), "?")
        slices = [(joint, j_obstacle, (0, 1), f"A_theta, slice theta1 = {theta1} deg",
                   ["theta2", "theta3"])]
    else:
        slices = []
        zero = [int(np.floor((0 - j_lower[k]) / j_resolution[k])) for k in range(3)]
        for depth in range(3):
            h, v = [a for a in range(3) if a != depth]
            index = [slice(None)] * 3
            index[depth] = zero[depth]
            at = j_lower[depth] + j_resolution[depth] * (zero[depth] + 0.5)
            slices.append((joint[tuple(index)],
                           None if j_obstacle is None else j_obstacle[tuple(index)], (h, v),
                           f"A_theta, slice theta{depth + 1} = {at:g} deg (cell centre)",
                           [f"theta{h + 1}", f"theta{v + 1}"]))
    for ax, (cells, obstacle, (h, v), title, axis) in zip(joint_axes, slices):
        draw_cells(ax, cells, obstacle, extent(j_lower, j_resolution, joint.shape, (h, v)))
        ax.set_xlabel(f"{axis[0]} (deg)")
        ax.set_ylabel(f"{axis[1]} (deg)")
        ax.set_title(title)
        ax.grid(False)
    if joint.ndim == 2:
        joint_axes[0].plot(*task["start"], **START_STYLE)
        joint_axes[0].plot(*task["end"], **END_STYLE)
    handles = [Patch(facecolor=FREE_COLOUR, edgecolor="black", linewidth=0.5,
                     label="free: A'_P (mm), A_theta (deg)"),
               Patch(facecolor=BLOCKED_COLOUR, label="blocked (not in the workspace)"),
               Patch(facecolor=OBSTACLE_COLOUR,
                     label="A_P cells touching the obstacle C; their image in joint space"),
               Line2D([], [], color="black", linestyle="--", label="the obstacle box C")]
    if joint.ndim == 2:
        handles += [Line2D([], [], linestyle="none", label="start", **START_STYLE),
                    Line2D([], [], linestyle="none", label="end", **END_STYLE)]
    fig.suptitle(f"{label}: the workspace in output space (mm) and joint space (deg)")
    fig.tight_layout(rect=(0, 0.06 if joint.ndim == 3 else 0.1, 1, 1))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), bbox_to_anchor=(0.5, 0))
    return fig


def cliques(ranks, cd):
    """Maximal groups of algorithms (indices sorted by rank) whose mean ranks lie within the
    critical difference: no pair inside differs significantly."""
    order = sorted(range(len(ranks)), key=lambda i: ranks[i])
    groups = []
    for start in range(len(order)):
        end = start
        while end + 1 < len(order) and ranks[order[end + 1]] - ranks[order[start]] < cd:
            end += 1
        if end > start and not any(s <= start and end <= e for s, e in groups):
            groups.append((start, end))
    return order, groups


def plot_critical_difference(across, colours):
    """Demšar's critical-difference diagram: mean ranks over problems on an axis (1 = best,
    left), the Nemenyi CD as a scale bar, and thick bars joining algorithms that do not differ
    significantly."""
    algorithms, ranks = across["algorithms"], across["mean_ranks"]
    cd = across.get("critical_difference")
    k = len(algorithms)
    order, groups = cliques(ranks, cd if cd is not None else 0.0)
    left = (k + 1) // 2  # the better half is labelled on the left
    clique_y = [-0.22 - 0.2 * g for g in range(len(groups))]
    first_row = min(clique_y, default=0.0) - 0.35
    row_y = [first_row - 0.32 * r for r in range(left)]
    bottom, top = row_y[-1] - 0.3, 1.15
    fig, ax = plt.subplots(figsize=(7.5, 0.8 + 1.35 * (top - bottom)))
    ax.set_xlim(-1.2, k + 2.2)
    ax.set_ylim(bottom, top)
    ax.axis("off")
    ax.plot([1, k], [0, 0], color="black", linewidth=1)
    for r in range(1, k + 1):
        ax.plot([r, r], [0, 0.08], color="black", linewidth=1)
        ax.text(r, 0.12, str(r), ha="center", va="bottom")
    ax.text((1 + k) / 2, 0.42, "mean rank over problems (1 = best)", ha="center")
    for position, i in enumerate(order):
        on_left = position < left
        y = row_y[position if on_left else k - 1 - position]
        x_text = 0.5 if on_left else k + 0.5
        ax.plot([ranks[i], ranks[i], x_text], [0, y, y], color=colours.get(algorithms[i], "k"),
                linewidth=1.4)
        ax.text(x_text + (-0.08 if on_left else 0.08), y, f"{algorithms[i]} ({ranks[i]:.2f})",
                ha="right" if on_left else "left", va="center")
    for (s, e), y in zip(groups, clique_y):
        ax.plot([ranks[order[s]] - 0.04, ranks[order[e]] + 0.04], [y, y], color="black",
                linewidth=3.5, solid_capstyle="butt")
    if cd is not None:
        y = 0.8
        ax.plot([1, 1 + cd], [y, y], color="black", linewidth=1.5)
        for x in (1, 1 + cd):
            ax.plot([x, x], [y - 0.06, y + 0.06], color="black", linewidth=1.5)
        ax.text(1 + cd + 0.12, y, f"CD = {cd:.3f} (Nemenyi, alpha = {across['alpha']:g})",
                va="center")
    ax.set_title(f"Critical differences over {across['blocks']} problems: "
                 f"Friedman p = {across['p_value']:.3g}, {iman_davenport(across, 'p')}")
    return fig


def iman_davenport(across, what):
    """Iman-Davenport's F and p, or "undefined" (null in report.json) when every problem ranks
    the algorithms alike: chi2 = N (k - 1) makes F's denominator 0."""
    if across["iman_davenport_f"] is None:
        return "Iman-Davenport F undefined (every problem ranks the algorithms alike)"
    p = f"p = {across['iman_davenport_p_value']:.3g}"
    if what == "p":
        return "Iman-Davenport " + p
    return f"Iman-Davenport F = {number(across['iman_davenport_f'], 4)}, {p}"


def number(value, digits=6):
    """A table cell for a number (an em dash for a missing one)."""
    if value is None:
        return "&mdash;"
    if isinstance(value, int):
        return str(value)
    return f"{value:.{digits}g}"


CSS = """
body { font: 15px/1.5 system-ui, -apple-system, "Segoe UI", sans-serif; color: #222;
       max-width: 1100px; margin: 2em auto; padding: 0 1em; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ddd;
     padding-bottom: 0.2em; margin-top: 2em; } h3 { margin-top: 1.5em; }
.meta { color: #666; } figure { margin: 1.2em 0; } figure img { max-width: 100%;
        border: 1px solid #eee; } figcaption { color: #555; font-size: 0.92em; }
table { border-collapse: collapse; font-size: 0.88em; margin: 0.8em 0; }
th, td { padding: 0.25em 0.6em; border-bottom: 1px solid #e5e5e5; text-align: right; }
th { background: #f6f6f6; } td:first-child, th:first-child { text-align: left; }
tr.best td { font-weight: 600; } .failed { color: #b00; } .swatch { display: inline-block; width: 0.8em; height: 0.8em;
       border-radius: 2px; margin-right: 0.4em; vertical-align: baseline; }
nav a { margin-right: 1em; } code { background: #f3f3f3; padding: 0 0.2em; }
details { margin: 0.5em 0; }
"""


def gap_text(gap):
    """A relative gap to the reference UB as a table cell."""
    return "&mdash;" if gap is None else f"{gap:.3e}"


def reference_html(problem):
    """Where the reference value comes from, with the certified bracket when there is one."""
    value = number(problem["reference_value"])
    reference = problem.get("reference")
    if reference:
        state = "certified" if reference["certified"] else "not certified"
        return (f"Reference value {value}: the UB of the problem's {state} reference, "
                f"LB = {reference['lb']:.9g} &le; F'* &le; UB = {reference['ub']:.9g} "
                f"(<code>{html.escape(reference['source'])}</code>); gaps are (f - UB) / UB")
    if problem["reference_source"] == "best_known":
        return f"Reference value {value} (best known)"
    return f"Reference value {value} (best found by any trial; no certified reference)"


def cell_table(problem, colours):
    """The per-algorithm statistics of one problem as an HTML table."""
    head = ["algorithm", "n", "mean", "std", "median", "q1", "q3", "best", "worst",
            "feasible", "success", "evaluations", "seconds", "vs best"]
    gaps = problem.get("reference") is not None  # the gap (f - UB) / UB to the certified UB
    if gaps:
        head += ["median gap", "best gap"]
    rows = ["<tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr>"]
    for c in problem["cells"]:
        name = html.escape(c["algorithm"])
        if c.get("failed"):  # report.json of an older trajbench has no count
            name += f' <span class="failed">&#9888; {c["failed"]} failed</span>'
        swatch = f'<span class="swatch" style="background:{colours.get(c["algorithm"], "#000")}">' \
                 "</span>"
        cells = [swatch + name, number(c["n"]), number(c["mean"]), number(c["stddev"], 3),
                 number(c["median"]), number(c["q1"]), number(c["q3"]), number(c["min"]),
                 number(c["max"]), f"{100 * c['feasibility_rate']:.0f}%",
                 f"{100 * c['success_rate']:.0f}%", f"{c['mean_evaluations']:.0f}",
                 f"{c['mean_seconds']:.3g}", c["versus_best"].replace("_", " ")]
        if gaps:
            cells += [gap_text(c.get("gap_median")), gap_text(c.get("gap_best"))]
        css = ' class="best"' if c["versus_best"] == "best" else ""
        rows.append(f"<tr{css}>" + "".join(f"<td>{x}</td>" for x in cells) + "</tr>")
    return "<table>\n" + "\n".join(rows) + "\n</table>"


def failures_html(problem):
    """The failed trials of each cell that has some, with their first messages."""
    parts = []
    for c in problem["cells"]:
        if not c.get("failed"):
            continue
        items = "".join(f"<li><code>{html.escape(m)}</code></li>"
                        for m in c.get("failure_messages", []))
        parts.append(f'<p class="failed"><strong>Failed trials: {c["failed"]} of {c["n"]} of '
                     f'{html.escape(c["algorithm"])}</strong> (in the statistics with their best '
                     f'value before failing, +inf without one). First messages:</p><ul>{items}</ul>')
    return "\n".join(parts)


def comparison_table(problem):
    """The pairwise Mann-Whitney tests of one problem, in a collapsed section."""
    if not problem["comparisons"]:
        return ""
    head = ["first", "second", "U", "p", "p (Holm)", "A12", "effect"]
    rows = ["<tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr>"]
    for c in problem["comparisons"]:
        cells = [html.escape(c["first"]), html.escape(c["second"]), number(c["u"]),
                 number(c["p_value"], 3), number(c["p_holm"], 3), number(c["a12"], 3),
                 c["magnitude"]]
        rows.append("<tr>" + "".join(f"<td>{x}</td>" for x in cells) + "</tr>")
    return ("<details><summary>Pairwise Mann-Whitney U tests (two-sided, Holm-adjusted); "
            "A12 &gt; 0.5: the first tends to be worse</summary>\n<table>\n" + "\n".join(rows)
            + "\n</table></details>")


def across_table(across, colours):
    """Mean ranks over problems and the Friedman statistics."""
    order = sorted(range(len(across["algorithms"])), key=lambda i: across["mean_ranks"][i])
    rows = ["<tr><th>algorithm</th><th>mean rank</th></tr>"]
    for i in order:
        a = across["algorithms"][i]
        rows.append(f'<tr><td><span class="swatch" style="background:{colours.get(a, "#000")}">'
                    f"</span>{html.escape(a)}</td><td>{across['mean_ranks'][i]:.3f}</td></tr>")
    stats = (f"Friedman chi&sup2; = {across['chi_square']:.4g}, p = {across['p_value']:.3g}; "
             f"{iman_davenport(across, 'F')}; Nemenyi critical difference "
             f"{number(across['critical_difference'], 4)} at alpha = {across['alpha']:g}, "
             f"over {across['blocks']} problems.")
    return "<table>\n" + "\n".join(rows) + "\n</table>\n<p>" + stats + "</p>"


CAPTIONS = {
    "convergence": "Best-so-far value against evaluations (log scale): the median over trials "
                   "(line) and the interquartile range (band); dashed: the reference value.",
    "final": "The final best value of every trial (filled: feasible, hollow: infeasible) over "
             "a box of the quartiles; dashed: the reference value.",
    "trajectories": "Each algorithm's best trial as a polyline from start (circle) to end "
                    "(star) over the cells of the workspace: free white, outside grey, the "
                    "obstacle's image red; dotted: an infeasible trajectory; dashed black: the "
                    "certified reference's UB trajectory, where the task has one.",
    "trajectories3d": "Each algorithm's best trial in joint space, projected on each pair of "
                      "drive angles: blue shading is the share of free configurations along the "
                      "third angle (grey: none), red the image of the obstacle.",
    "workspace": "Top: the output workspace A_P in slices through the obstacle C (red); "
                 "bottom: the joint workspace A_theta with the obstacle's image (red).",
    "ecdf": "Runtime ECDF: the fraction of (trial, target) pairs, over 51 targets f_ref + "
            "delta |f_ref| (delta 10 to 1e-4), reached within the budget; AUC: the area over "
            "log10(evaluations) from 1 to the problem's budget, normalised to [0, 1].",
    "ert": "Expected running time (evaluations of all trials until the target or their end, "
           "over the successes) against the target; band: the bootstrap 95% interval; no point "
           "where no trial reached the target.",
    "ecdf-all": "Runtime ECDF aggregated over the problems (each weighted equally) on "
                "evaluations / dimension, as COCO; targets relative to each problem's f_ref "
                "(best known, else the best found in this folder, per problem above); legend: "
                "rank by AUC.",
    "cd": "Mean ranks of the algorithms' median final values over problems; algorithms joined "
          "by a bar do not differ significantly by the Nemenyi test (their ranks are closer "
          "than the critical difference, CD).",
}


def figure_html(out, path, caption):
    """A figure with its caption, or nothing when the image was not made."""
    if path is None or not path.is_file():
        return ""
    rel = path.relative_to(out).as_posix()
    return (f'<figure><a href="{html.escape(rel)}"><img src="{html.escape(rel)}" '
            f'alt="{html.escape(path.stem)}"></a><figcaption>{caption}</figcaption></figure>')


def export_links(out, export_dir):
    """Links to a task's exported files (JSON cell sets, STL boundaries) for other tools."""
    if export_dir is None:
        return ""
    files = sorted(p for p in export_dir.iterdir() if p.suffix in (".json", ".stl"))
    links = ", ".join(f'<a href="{html.escape(p.relative_to(out).as_posix())}">{p.name}</a>'
                      for p in files)
    has_stl = any(p.suffix == ".stl" for p in files)  # `--stl`: the STL export is opt-in
    stl = "3D boundaries as STL for Blender or ParaView, " if has_stl else ""
    return f"<p>Exports (cell sets as JSON, {stl}the best trajectories): {links}</p>"


SUITE_LEGEND = [
    ("mean rank", "the rank (1 = best) by median final value on each instance, averaged over "
                  "the instances (Friedman)"),
    ("mean trial AUC", "per instance, the mean over its trials of each trial's area under its "
                       "ECDF of targets against log evaluations (0 to 1), averaged over the "
                       "instances; not the aggregated ECDF's AUC below"),
    ("median gap", "over the instances with a reference, the median of the cell's median "
                   "(f - UB) / UB"),
    ("success rate", "over those instances, the mean share of trials within the tolerance of "
                     "the UB"),
    ("solved", "on how many of those instances the best of the trials is within the "
               "tolerance (one trial is enough)"),
]


def suite_group_table(suite, group, colours):
    """One ranking table of suite.json (overall or a family's), best mean rank first."""
    yours = set(suite.get("yours", []))
    rows = ["<tr><th>algorithm</th><th>mean rank</th><th>mean trial AUC</th>"
            "<th>median gap</th><th>success rate</th><th>solved</th></tr>"]
    entries = sorted(group["algorithms"], key=lambda a: a["mean_rank"])
    for a in entries:
        name = html.escape(a["algorithm"]) + (" <b>(yours)</b>" if a["algorithm"] in yours else "")
        rate = a.get("success_rate")
        rows.append(
            f'<tr><td><span class="swatch" style="background:{colours.get(a["algorithm"], "#000")}">'
            f"</span>{name}</td><td>{a['mean_rank']:.2f}</td><td>{number(a['mean_auc'], 3)}</td>"
            f"<td>{gap_text(a['median_gap'])}</td>"
            f"<td>{'-' if rate is None else f'{100 * rate:.0f}%'}</td>"
            f"<td>{a['solved']} of {group['referenced']}</td></tr>")
    stats = ""
    if group.get("tested"):
        f = group["friedman"]
        stats = (f"<p>Friedman over {len(group['instances'])} instances: chi&sup2; = "
                 f"{f['chi_square']:.4g}, p = {f['p_value']:.3g}; Nemenyi critical difference "
                 f"{number(f['critical_difference'], 3)} at alpha = {suite['alpha']:g}.</p>")
    return "<table>\n" + "\n".join(rows) + "\n</table>\n" + stats


def suite_html(out, suite, figures, colours):
    """The suite's section, first on a suite's page: the ranking over all instances with what
    each column is, the aggregated ECDF, the critical-difference diagram, then each family."""
    parts = ['<h2 id="suite">The suite</h2>',
             f"<p>{len(suite['instances'])} instances of {html.escape(suite['spec_name'])}, "
             f"{len(suite['algorithms'])} algorithms; the tolerance of success rates and "
             f"&ldquo;solved&rdquo; is {suite.get('tolerance', 0):g} (relative to the "
             "instance's reference UB).</p>",
             suite_group_table(suite, suite["overall"], colours),
             "<ul>" + "".join(f"<li><b>{html.escape(k)}</b>: {html.escape(v)}.</li>"
                              for k, v in SUITE_LEGEND) + "</ul>"]
    parts.append(anytime_html(out, figures.get("", {})))
    parts.append(figure_html(out, figures.get("", {}).get("cd"), CAPTIONS["cd"]))
    for group in suite.get("families", []):
        parts.append(f"<h3>{html.escape(group['family'])} ({len(group['instances'])} "
                     f"instances)</h3>")
        parts.append(suite_group_table(suite, group, colours))
    return "\n".join(p for p in parts if p)


def suite_instance_table(suite, label):
    """Per instance: the median gap, the success rate and the ERT at three named targets."""
    rows = ["<tr><th>algorithm</th><th>median gap</th><th>success rate</th>"
            "<th>ERT to UB (1 + 1e-1)</th><th>ERT to UB (1 + 1e-2)</th>"
            "<th>ERT to UB (1 + 1e-3)</th></tr>"]
    yours = set(suite.get("yours", []))
    for cell in suite.get("cells", []):
        if cell["instance"] != label:
            continue
        erts = [cell["ert"].get(k) for k in ("0.1", "0.01", "0.001")]
        shown = ["-" if e is None else ("&infin;" if e == "inf" else f"{e:.3g}") for e in erts]
        name = html.escape(cell["algorithm"]) + (" (yours)" if cell["algorithm"] in yours else "")
        rows.append(f"<tr><td>{name}</td><td>{gap_text(cell['gap_median'])}</td>"
                    f"<td>{100 * cell['success_rate']:.0f}%</td>"
                    + "".join(f"<td>{x}</td>" for x in shown) + "</tr>")
    return ("<p>Success rate: the share of trials within the tolerance of the UB; ERT: the "
            "evaluations all trials spent until they reached the target (or in all), over the "
            "trials that reached it (&infin;: none did).</p><table>\n" + "\n".join(rows)
            + "\n</table>")


def write_page(out, manifest, report, figures, exports, colours):
    """figures.html: the tables of report.json and the figures, one self-contained page."""
    spec = manifest.get("spec", {})
    title = html.escape(f"trajbench report: {report['name']}")
    parts = [f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
             f"<title>{title}</title>\n<style>{CSS}</style></head><body>",
             f"<h1>{title}</h1>",
             f"<p class=\"meta\">{report['trials']} trials of {len(report['problems'])} "
             f"problem(s) &times; {len(spec.get('algorithms', []))} algorithm(s); seed "
             f"{spec.get('seed', '?')}; started {html.escape(manifest.get('started_at', '?'))}; "
             f"trajbench {html.escape(manifest.get('trajbench_version', '?'))} "
             f"({html.escape(manifest.get('git_commit', '?'))}). A trial succeeds within "
             f"{100 * report['options']['success_relative']:g}% of the reference value; marks "
             f"at alpha = {report['options']['alpha']:g} after Holm's adjustment.</p>"]
    nav = [f'<a href="#{html.escape(slug(p["label"]))}">{html.escape(p["label"])}</a>'
           for p in report["problems"]]
    suite = read_json(out / "suite.json") if (out / "suite.json").is_file() else None
    if suite is not None:
        nav.insert(0, '<a href="#suite">the suite</a>')
    else:
        nav.append('<a href="#across">across problems</a>')
    parts.append("<nav>" + "".join(nav) + "</nav>")
    if suite is not None:  # a suite's run leads with the suite: the ranking, then the instances
        parts.append(suite_html(out, suite, figures, colours))
    for problem in report["problems"]:
        label = problem["label"]
        got = figures.get(label, {})
        parts.append(f'<h2 id="{html.escape(slug(label))}">{html.escape(label)}</h2>')
        parts.append(f"<p>{reference_html(problem)}; "
                     f"lowest median: {html.escape(problem['best_algorithm'])}.</p>")
        parts.append(cell_table(problem, colours))
        parts.append(failures_html(problem))
        if suite is not None:
            parts.append(suite_instance_table(suite, label))
        parts.append(comparison_table(problem))
        parts.append(figure_html(out, got.get("convergence"), CAPTIONS["convergence"]))
        parts.append(figure_html(out, got.get("final"), CAPTIONS["final"]))
        parts.append(figure_html(out, got.get("trajectories"), CAPTIONS[got.get("trajectory_kind",
                                                                        "trajectories")]))
        parts.append(figure_html(out, got.get("workspace"), CAPTIONS["workspace"]))
        parts.append(anytime_html(out, got))
        parts.append(export_links(out, exports.get(label)))
    if suite is None:
        parts.append('<h2 id="across">Across problems</h2>')
        if report.get("across"):
            parts.append(across_table(report["across"], colours))
            parts.append(figure_html(out, figures.get("", {}).get("cd"), CAPTIONS["cd"]))
        else:
            parts.append(f"<p>{html.escape(report.get('across_note') or 'Not computed.')}</p>")
        parts.append(anytime_html(out, figures.get("", {})))
    parts.append("<p class=\"meta\">Made by figures/make_figures.py from manifest.json, "
                 "trials.jsonl, report.json, convergence.csv and export/; rerun it to restyle."
                 "</p></body></html>")
    page = out / "figures.html"
    page.write_text("\n".join(p for p in parts if p) + "\n", encoding="utf-8")
    return page


# --- Anytime performance (report.json's "anytime"): ECDFs and ERT against the target. ---

def anytime_reference_text(problem):
    """What the targets are relative to, said in every caption."""
    if problem["reference_source"] == "reference":
        return (f"f_ref = {problem['reference_value']:.6g}, the UB of the problem's certified "
                "reference")
    if problem["reference_source"] == "best_known":
        return f"f_ref = {problem['reference_value']:.6g}, the problem's best-known value"
    return (f"f_ref = {problem['reference_value']:.6g}, the best value found in this folder "
            "(no best-known value)")


def ecdf_figure(curves, xlabel, title):
    """An ECDF figure: `curves` as (points [[budget, fraction], ...], colour, legend label)
    steps on a log budget axis."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for points, colour, name in curves:
        data = np.array(points, dtype=float)
        ax.plot(data[:, 0], data[:, 1], drawstyle="steps-post", linewidth=1.8, color=colour,
                label=name)
    ax.set_xscale("log")
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("fraction of (trial, target) pairs")
    ax.set_title(title)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    return fig


def plot_ecdf(label, problem, colours):
    """Runtime ECDF of one problem: fraction of (trial, target) pairs reached by budget b."""
    curves = [(cell["ecdf"], colours.get(cell["algorithm"]),
               f"{cell['algorithm']} (AUC {cell['auc']:.3f})") for cell in problem["cells"]]
    return ecdf_figure(curves, "evaluations (log scale)",
                       f"{label}: runtime ECDF over {len(problem['targets'])} targets")


def plot_ecdf_aggregated(anytime, colours):
    """The ECDF over all problems, budget per dimension, each problem weighted equally."""
    curves = [(agg["ecdf"], colours.get(agg["algorithm"]),
               f"{agg['rank']}. {agg['algorithm']} (AUC {agg['auc']:.3f}, "
               f"{agg['problems']} problems)")
              for agg in sorted(anytime["aggregated"], key=lambda a: a["rank"])]
    return ecdf_figure(curves, "evaluations / dimension (log scale)",
                       f"runtime ECDF over {len(anytime['problems'])} problems")


def plot_ert(label, problem, colours):
    """ERT against the target's delta (or value), with the bootstrap interval as a band."""
    fig, ax = plt.subplots(figsize=(7, 4.2))
    relative = all(e["delta"] is not None for e in problem["cells"][0]["ert"])
    reached = False  # a log axis needs one finite ERT
    for cell in problem["cells"]:
        xs = [e["delta"] if relative else e["target"] for e in cell["ert"]]
        inf = float("inf")
        ert = np.array([inf if e["ert"] is None else e["ert"] for e in cell["ert"]])
        low = np.array([inf if e["ci_low"] is None else e["ci_low"] for e in cell["ert"]])
        high = np.array([inf if e["ci_high"] is None else e["ci_high"] for e in cell["ert"]])
        colour = colours.get(cell["algorithm"])
        reached = reached or bool(np.isfinite(ert).any())
        ax.plot(xs, np.where(np.isfinite(ert), ert, np.nan), marker="o", markersize=3,
                linewidth=1.5, color=colour, label=cell["algorithm"])
        ax.fill_between(xs, np.where(np.isfinite(low), low, np.nan),
                        np.where(np.isfinite(high), high, np.nan), color=colour, alpha=0.18,
                        linewidth=0)
    ax.set_xscale("log" if relative else "linear")
    if reached:
        ax.set_yscale("log")
    else:
        ax.set_ylim(0, 1)
        ax.set_yticks([])
        ax.text(0.5, 0.5, "no trial reached any target", transform=ax.transAxes, ha="center",
                va="center")
    ax.invert_xaxis()
    ax.set_xlabel("target delta: f_ref + delta |f_ref| (log scale, harder to the right)"
                  if relative else "target value (harder to the right)")
    ax.set_ylabel("ERT, evaluations (log scale)")
    ax.set_title(f"{label}: expected running time to each target")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    return fig


def make_anytime_figures(report, fig_dir, formats, colours, figures):
    """The anytime figures into `figures` (per problem label, and "" for the aggregate)."""
    anytime = report.get("anytime")
    if not anytime:
        return []
    written = []
    for problem in anytime["problems"]:
        label = problem["label"]
        got = figures.setdefault(label, {})
        for kind, fig in [("ecdf", plot_ecdf(label, problem, colours)),
                          ("ert", plot_ert(label, problem, colours))]:
            paths = save(fig, fig_dir, f"{kind}-{slug(label)}", formats)
            written += paths
            got[kind] = paths[0]
            got[kind + "_caption"] = anytime_reference_text(problem)
    if anytime["aggregated"]:
        paths = save(plot_ecdf_aggregated(anytime, colours), fig_dir, "ecdf-all", formats)
        written += paths
        figures.setdefault("", {})["ecdf"] = paths[0]
    return written


def anytime_html(out, got):
    """The anytime figures of one problem (or of all, for ""), with their captions."""
    if "ecdf" in got and "ecdf_caption" not in got:
        return figure_html(out, got["ecdf"], CAPTIONS["ecdf-all"])
    return "".join(figure_html(out, got.get(kind), f"{CAPTIONS[kind]} Targets relative to "
                               f"{got.get(kind + '_caption', '')}.") for kind in ("ecdf", "ert"))


def make_all(result_dir, out, formats):
    """Every figure and the page; returns the paths written."""
    manifest = read_json(result_dir / "manifest.json")
    trials = read_trials(trials_path(result_dir))
    report = read_json(out / "report.json")
    series = read_convergence(out / "convergence.csv")
    algorithms = [a["label"] for a in manifest["spec"]["algorithms"]]
    colours = algorithm_colours(algorithms)
    export_root = out / "export"
    exports = {}
    if (export_root / "tasks.json").is_file():
        exports = {t["problem"]: export_root / t["directory"]
                   for t in read_json(export_root / "tasks.json")}
    fig_dir = out / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    written, figures = [], {}
    for problem in report["problems"]:
        label = problem["label"]
        unit = unit_of(manifest, label)
        got = figures.setdefault(label, {})
        for kind, fig in [
            ("convergence", plot_convergence(label, algorithms, series, problem, unit, colours)),
            ("final", plot_final(label, algorithms, trials, problem, unit, colours)),
        ]:
            paths = save(fig, fig_dir, f"{kind}-{slug(label)}", formats)
            written += paths
            got[kind] = paths[0]
        if label not in exports:
            continue
        task, best, grids = load_task(exports[label])
        if task["space_dimension"] == 2:
            fig = plot_trajectories_2d(label, task, best, grids, colours)
        else:
            fig = plot_trajectories_3d(label, task, best, grids, colours)
            got["trajectory_kind"] = "trajectories3d"
        paths = save(fig, fig_dir, f"trajectories-{slug(label)}", formats)
        written += paths
        got["trajectories"] = paths[0]
        if "A_P" in grids and "A_P_free" in grids and "A_theta" in grids:
            paths = save(plot_workspace(label, task, grids), fig_dir,
                         f"workspace-{slug(label)}", formats)
            written += paths
            got["workspace"] = paths[0]
    if report.get("across"):
        paths = save(plot_critical_difference(report["across"], colours), fig_dir,
                     "critical-difference", formats)
        written += paths
        figures[""] = {"cd": paths[0]}
    written += make_anytime_figures(report, fig_dir, formats, colours, figures)
    written.append(write_page(out, manifest, report, figures, exports, colours))
    return written


def main():
    """Parses the arguments and makes everything."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("result_dir", type=pathlib.Path, help="result folder")
    parser.add_argument("--out", type=pathlib.Path,
                        help="where report.json, convergence.csv and export/ are, and the "
                             "figures go (default: the result folder)")
    parser.add_argument("--formats", default="png,svg",
                        help="comma-separated image formats (default: png,svg; the page shows "
                             "the first)")
    args = parser.parse_args()
    out = args.out or args.result_dir
    formats = [f for f in args.formats.split(",") if f]
    for needed in [args.result_dir / "manifest.json", trials_path(args.result_dir),
                   out / "report.json", out / "convergence.csv"]:
        if not needed.is_file():
            sys.exit(f"make_figures.py: {needed} is missing; run `trajbench report "
                     f"{args.result_dir}` first")
    plt.rcParams.update(STYLE)
    written = make_all(args.result_dir, out, formats)
    print(f"figures: wrote {len(written) - 1} image files into {out / 'figures'} and "
          f"{out / 'figures.html'}")


if __name__ == "__main__":
    main()
