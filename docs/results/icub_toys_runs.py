"""The tables of docs/results/icub-toys.md from finished icub-toys runs
(``drake-curio run icub-toys ... --out RUNS/<algorithm>-<teacher>-s<seed>``):
per condition (algorithm, teacher) the views of the database recognised at
the end and on the way (every run, their mean and spread), the f-measure
per toy with Welch's test between the learners, the share of trials per
toy and per strategy (all trials, and the trials chosen by interest or, for
Random, at random: the opening's asks left out), and what the trials did
(acted, held, out of reach, the side they left the toy on).

    python docs/results/icub_toys_runs.py RUNS
"""

import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

from scipy import stats

from drake_curio.experiments.icub_toys.learner import STRATEGIES
from drake_curio.experiments.icub_toys.outcomes import SIDE_CHANGE, outcome_shares
from drake_curio.experiments.icub_toys.views import TOYS
from drake_curio.files import RunFileError
from drake_curio.runner.learning_run import read_finished_run


def load(root: Path) -> dict[tuple[str, str], list]:
    runs = defaultdict(list)
    for directory in sorted(root.iterdir()):
        if not (directory / "config.json").exists():
            continue
        try:
            run = read_finished_run(directory)
        except RunFileError as error:  # under way
            print(f"skipped: {error}", file=sys.stderr)
            continue
        key = (run.config["learner"]["algorithm"], run.config["world"]["teacher"])
        runs[key].append((directory.name, run))
    return dict(sorted(runs.items(), key=lambda kv: (kv[0][1], kv[0][0] != "sgim-acts")))


def spread(values, digits: int = 1) -> str:
    """Mean ± std over runs (the mean alone for one run)."""
    values = np.asarray(values, dtype=float)
    mean = f"{values.mean():.{digits}f}"
    return f"{mean} ± {values.std(ddof=1):.{digits}f}" if len(values) > 1 else mean


def percent(shares) -> str:
    return spread(100 * np.asarray(shares, dtype=float), 0)


def main(root: Path) -> None:
    runs = load(root)
    print("## Views of the database recognised (of 320)\n")
    x = next(iter(runs.values()))[0][1].evaluation["episode"]
    checkpoints = [i for i in range(len(x)) if x[i] in (20, 50, 100, x[-1])]
    print("| condition | runs | " + " | ".join(f"after {int(x[i])} trials"
                                           for i in checkpoints) + " | each run at the end |")
    print("|---|---|" + "---|" * (len(checkpoints) + 1))
    for (algorithm, teacher), group in runs.items():
        cells = [spread([run.evaluation["correct"][i] for _, run in group]) for i in checkpoints]
        final = ", ".join(f"{run.evaluation['correct'][-1]:.0f}" for _, run in group)
        print(f"| {algorithm}, {teacher} | {len(group)} | " + " | ".join(cells) + f" | {final} |")
    print("\n## f-measure per toy at the end (mean ± std over runs)\n")
    print("| condition | " + " | ".join(TOYS) + " |")
    print("|---|" + "---|" * len(TOYS))
    for (algorithm, teacher), group in runs.items():
        print(f"| {algorithm}, {teacher} | " + " | ".join(
            spread([run.evaluation[f"f_{t}"][-1] for _, run in group], 2) for t in TOYS) + " |")
    print("\n## Welch's test on the views recognised, SGIM-ACTS against Random (t, two-sided p)\n")
    print("| teacher | " + " | ".join(f"after {int(x[i])} trials" for i in checkpoints) + " |")
    print("|---|" + "---|" * len(checkpoints))
    for teacher in dict.fromkeys(t for _, t in runs):
        pair = [runs.get((a, teacher), []) for a in ("sgim-acts", "random")]
        if min(len(g) for g in pair) < 2:
            continue
        cells = []
        for i in checkpoints:
            a, b = ([run.evaluation["correct"][i] for _, run in g] for g in pair)
            test = stats.ttest_ind(a, b, equal_var=False)
            cells.append(f"t = {test.statistic:.2f}, p = {test.pvalue:.3f}")
        print(f"| {teacher} | " + " | ".join(cells) + " |")
    for title, chosen in (("all trials", None), ("the trials chosen by interest (SGIM-ACTS) or at random (Random); "
                                                 "the opening left out", ("interest", "random-goal"))):
        print(f"\n## Share of trials per toy and per strategy, {title} (%, mean ± std; each run's cubes share)\n")
        print("| condition | trials per run | " + " | ".join(TOYS) + " | " + " | ".join(STRATEGIES)
              + " | cubes, each run |")
        print("|---|---|" + "---|" * (len(TOYS) + len(STRATEGIES) + 1))
        for (algorithm, teacher), group in runs.items():
            kept = [[r for r in run.records if chosen is None or r.get("chosen") in chosen] for _, run in group]
            if not all(kept):
                continue
            toys = np.array([[np.mean([r["outcome"]["toy"] == t for r in rs]) for t in TOYS] for rs in kept])
            strategies = np.array([[np.mean([r["strategy"] == s for r in rs]) for s in STRATEGIES] for rs in kept])
            cells = [percent(column) for column in (*toys.T, *strategies.T)]
            cubes = ", ".join(f"{100 * v:.0f}" for v in toys[:, TOYS.index("cubes")])
            print(f"| {algorithm}, {teacher} | {spread([len(rs) for rs in kept])} | " + " | ".join(cells)
                  + f" | {cubes} |")
    print(f"\n## What the robot's strategies did to the toy (trials with a before, all runs): left on another "
          f"side (a turn over {SIDE_CHANGE:.0f} degrees), out of reach, median distance moved\n")
    print("| condition | push: trials | side changed | out of reach | distance (m) | take-lift-drop: trials | "
          "side changed | out of reach | distance (m) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for (algorithm, teacher), group in runs.items():
        cells = []
        for strategy in ("push", "take-lift-drop"):
            shares = [outcome_shares(run.records, strategy) for _, run in group]
            n = sum(o["trials"] for o in shares)
            weighted = {k: sum(o[k] * o["trials"] for o in shares if o["trials"]) / max(n, 1)
                        for k in ("side_changed", "lost")}
            distance = np.median([o["distance"] for o in shares if o["trials"]]) if n else np.nan
            cells += [f"{n}", f"{100 * weighted['side_changed']:.0f} %", f"{100 * weighted['lost']:.0f} %",
                      f"{distance:.3f}"]
        print(f"| {algorithm}, {teacher} | " + " | ".join(cells) + " |")
    print("\n## The share of the strategies' trials that left the toy on another side, per toy (all conditions; "
          "trials with a before)\n")
    every = [run for group in runs.values() for _, run in group]
    print("| strategy | " + " | ".join(TOYS) + " |")
    print("|---|" + "---|" * len(TOYS))
    for strategy in ("push", "take-lift-drop"):
        cells = []
        for toy in TOYS:
            shares = [outcome_shares([r for r in run.records if r["outcome"]["toy"] == toy], strategy) for run in every]
            n = sum(o["trials"] for o in shares)
            changed = sum(o["side_changed"] * o["trials"] for o in shares if o["trials"])
            cells.append(f"{100 * changed / n:.0f} % of {n}" if n else "-")
        print(f"| {strategy} | " + " | ".join(cells) + " |")
    print("\n## What the trials did (% of each strategy's trials, all runs)\n")
    print("| condition | push acted | take-lift-drop acted | take-lift-drop held | toy out of reach | "
          "episodes with a toy switch |")
    print("|---|---|---|---|---|---|")
    for (algorithm, teacher), group in runs.items():
        records = [r for _, run in group for r in run.records]

        def share(strategy, field, records=records):
            chosen = [r for r in records if r["strategy"] == strategy]
            return f"{100 * np.mean([r['outcome'][field] for r in chosen]):.0f}" if chosen else "-"

        lost = f"{100 * np.mean([r['outcome']['lost'] for r in records]):.1f}"
        switched = f"{100 * np.mean([r['outcome']['switched'] for r in records if r['execution'] == 0]):.0f}"
        print(f"| {algorithm}, {teacher} | {share('push', 'moved')} | {share('take-lift-drop', 'moved')} | "
              f"{share('take-lift-drop', 'held')} | {lost} | {switched} |")
    print("\n## Competence gamma of the trials, mean per strategy (each view judged before it is learnt)\n")
    print("| condition | " + " | ".join(STRATEGIES) + " |")
    print("|---|" + "---|" * len(STRATEGIES))
    for (algorithm, teacher), group in runs.items():
        records = [r for _, run in group for r in run.records]
        print(f"| {algorithm}, {teacher} | " + " | ".join(
            f"{np.mean([r['competence'] for r in records if r['strategy'] == s]):.2f}" for s in STRATEGIES) + " |")


if __name__ == "__main__":
    main(Path(sys.argv[1]))
