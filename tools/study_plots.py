#!/usr/bin/python3
"""Plots of a study (docs/study.md) from its tidy table, STUDY_DIR/study.csv alone.

    tools/study_plots.py STUDY_DIR [--against POLICY]

Writes into STUDY_DIR/plots/, each as PNG and SVG:
  pose_difference.{png,svg}   per score, each policy's largest pose difference from `paper`
                              (metres; pose_difference_from_paper_m), grouped bars
  metrics_<score>.{png,svg}   per score, one panel per metric whose value differs between
                              policies, a bar per policy (policies with seeds: mean over seeds)
  pose_curve_<score>.{png,svg}  per score, from STUDY_DIR/pose_curves.csv when the study wrote
                              it: over the score's time, the largest distance of a joint from
                              the same joint under `paper` (cm), a line per policy, or for
                              POLICY alone with --against (the two chosen policies: paper and
                              POLICY); policies with seeds: mean over seeds
  first_actor_<score>.{png,svg}  per score, from STUDY_DIR/first_actors.csv when the study
                              wrote it: a timeline per run (policy, and seed) of which
                              processor its priority order served first each cycle
The SVGs carry no date and fixed ids (svg.hashsalt), so that a rerun gives the same files.
Needs python3-matplotlib (scripts/setup.sh), hence /usr/bin/python3: Debian's interpreter, which a
PATH python3 (pyenv, a venv) may not be.
"""
import csv
import os
import sys
from collections import OrderedDict
from fractions import Fraction

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams["svg.hashsalt"] = "labansim-study"
plt.rcParams["font.size"] = 9
plt.rcParams["svg.fonttype"] = "none"  # text stays text: readable, and searchable by the test


def rows_of(path, expected, what):
    """The rows of the CSV at `path` as dicts, after checking its header is `expected`."""
    with open(path, newline="") as f:
        rows = csv.DictReader(f)
        if rows.fieldnames != expected:
            sys.exit(f"{path}:1:1: error: not {what}\n  expected the header {','.join(expected)}")
        return list(rows)


def read(path):
    """{score: {policy: {metric: [values over seeds]}}}, in the CSV's order."""
    table = OrderedDict()
    for row in rows_of(path, ["score", "policy", "seed", "metric", "value", "where", "when"], "a study table"):
        by_policy = table.setdefault(row["score"], OrderedDict())
        by_metric = by_policy.setdefault(row["policy"], OrderedDict())
        by_metric.setdefault(row["metric"], []).append(float(row["value"]))
    return table


# One colour per policy in every plot, in the registry's order (docs/priorities.md).
POLICIES = ["paper", "proximal-first", "distal-first", "narrowest-scope-first", "contacts-first",
            "round-robin", "random"]


def colour(policy):
    return f"C{POLICIES.index(policy) if policy in POLICIES else len(POLICIES)}"


def mean(values):
    return sum(values) / len(values)


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), metadata={"Date": None} if ext == "svg" else None,
                    dpi=110)
    plt.close(fig)


def short(score):
    return os.path.splitext(os.path.basename(score))[0]


def pose_difference(table, out):
    scores = list(table)
    policies = [p for p in next(iter(table.values())) if p != "paper"]
    fig, ax = plt.subplots(figsize=(max(6, 0.55 * len(scores) + 2), 6))
    width = 0.8 / max(1, len(policies))
    for k, policy in enumerate(policies):
        values = [mean(table[s].get(policy, {}).get("pose_difference_from_paper_m", [0])) * 100 for s in scores]
        ax.bar([i + k * width for i in range(len(scores))], values, width, label=policy,
               color=colour(policy))
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(scores))])
    ax.set_xticklabels([short(s) for s in scores], rotation=60, ha="right")
    ax.set_ylabel("pose difference from paper (cm)")
    ax.set_title("How far each policy's figure ends up from the paper's, per score")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    save(fig, out, "pose_difference")


def metric_bars(score, by_policy, out):
    policies = list(by_policy)
    metrics = [m for m in next(iter(by_policy.values()))
               if len({round(mean(by_policy[p].get(m, [0])), 9) for p in policies}) > 1]
    if not metrics:
        metrics = ["cycles_count"]
    cols = min(3, len(metrics))
    rows = (len(metrics) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 2.6 * rows), squeeze=False)
    for n, metric in enumerate(metrics):
        ax = axes[n // cols][n % cols]
        ax.bar(range(len(policies)), [mean(by_policy[p].get(metric, [0])) for p in policies],
               color=[colour(p) for p in policies])
        ax.set_title(metric, fontsize=8)
        ax.set_xticks(range(len(policies)))
        ax.set_xticklabels(policies, rotation=45, ha="right", fontsize=7)
    for n in range(len(metrics), rows * cols):
        axes[n // cols][n % cols].axis("off")
    fig.suptitle(short(score))
    fig.tight_layout()
    save(fig, out, "metrics_" + short(score))


def read_curves(path):
    """{score: {policy: {time: [metres over seeds]}}}, in the CSV's order; None without the file."""
    if not os.path.exists(path):
        return None
    curves = OrderedDict()
    for row in rows_of(path, ["score", "policy", "seed", "time", "metres"], "a pose-curve table"):
        by_time = curves.setdefault(row["score"], OrderedDict()).setdefault(row["policy"], OrderedDict())
        by_time.setdefault(Fraction(row["time"]), []).append(float(row["metres"]))
    return curves


def pose_curve(score, by_policy, against, out):
    fig, ax = plt.subplots(figsize=(6.4, 3.4))
    for policy, by_time in by_policy.items():
        if against and policy != against:
            continue
        times = list(by_time)
        ax.plot([float(t) for t in times], [mean(by_time[t]) * 100 for t in times], label=policy,
                color=colour(policy), linewidth=1.2)
    ax.set_xlabel("time (units of the score)")
    ax.set_ylabel("largest joint distance from paper (cm)")
    ax.set_title(short(score) + (f": {against} against paper" if against else ": each policy against paper"),
                 fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, out, "pose_curve_" + short(score))


def read_first_actors(path):
    """{score: {run label: [(time, processor)]}}, in the CSV's order; None without the file."""
    if not os.path.exists(path):
        return None
    table = OrderedDict()
    for row in rows_of(path, ["score", "policy", "seed", "time", "figure", "processor"], "a first-actor table"):
        label = row["policy"] + (f" seed={row['seed']}" if row["seed"] else "")
        runs = table.setdefault(row["score"], OrderedDict())
        runs.setdefault(label, []).append((Fraction(row["time"]), row["figure"], row["processor"]))
    return table


def first_actor_timeline(score, runs, out):
    figures = {fig for entries in runs.values() for _, fig, _ in entries}
    def name(fig, processor):
        return f"{fig} {processor}" if len(figures) > 1 else processor
    processors = []
    for entries in runs.values():
        for _, fig, proc in entries:
            if name(fig, proc) not in processors:
                processors.append(name(fig, proc))
    labels = list(runs)
    fig, ax = plt.subplots(figsize=(6.8, 0.45 * len(labels) + 1.6))
    for k, processor in enumerate(processors):
        xs, ys = [], []
        for row, label in enumerate(labels):
            for time, figure, proc in runs[label]:
                if name(figure, proc) == processor:
                    xs.append(float(time))
                    ys.append(row)
        ax.scatter(xs, ys, s=14, marker="s", color=f"C{k % 10}", label=processor)
    ax.set_yticks(range(len(labels)))
    ax.set_yticklabels(labels, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("time (units of the score)")
    ax.set_title(short(score) + ": the processor served first each cycle", fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1), borderaxespad=0)
    fig.tight_layout()
    save(fig, out, "first_actor_" + short(score))


def main(argv):
    against = None
    if len(argv) == 4 and argv[2] == "--against":
        against = argv[3]
        if against == "paper" or (against not in POLICIES):
            sys.exit(f"tools/study_plots.py: error: --against takes a policy other than paper: one of "
                     f"{', '.join(POLICIES[1:])}; found '{against}'")
    elif len(argv) != 2:
        sys.exit("usage: tools/study_plots.py STUDY_DIR [--against POLICY]")
    table = read(os.path.join(argv[1], "study.csv"))
    if not table:
        sys.exit(f"{argv[1]}/study.csv: error: no runs in the table")
    out = os.path.join(argv[1], "plots")
    os.makedirs(out, exist_ok=True)
    pose_difference(table, out)
    for score, by_policy in table.items():
        metric_bars(score, by_policy, out)
    curves = read_curves(os.path.join(argv[1], "pose_curves.csv"))
    for score, by_policy in (curves or {}).items():
        if against and against not in by_policy:
            continue
        pose_curve(score, by_policy, against, out)
    firsts = read_first_actors(os.path.join(argv[1], "first_actors.csv"))
    for score, runs in (firsts or {}).items():
        first_actor_timeline(score, runs, out)


if __name__ == "__main__":
    main(sys.argv)
