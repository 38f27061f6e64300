"""The tables of docs/results/icub-toys.md from finished icub-toys runs
(``drake-curio run icub-toys ... --out RUNS/<algorithm>-<teacher>-s<seed>``):
per condition (algorithm, teacher) the views of the database recognised at
the end and on the way (every run, their mean and spread), the f-measure
per toy, the share of trials per toy and per strategy, and what the trials
did (acted, held, out of reach).

    python docs/results/icub_toys_runs.py RUNS
"""

import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

from drake_curio.experiments.icub_toys.learner import STRATEGIES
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


def spread(values) -> str:
    values = np.asarray(values, dtype=float)
    return f"{values.mean():.1f} ± {values.std(ddof=1):.1f}" if len(values) > 1 else f"{values.mean():.1f}"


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
            f"{np.mean([run.evaluation[f'f_{t}'][-1] for _, run in group]):.2f} ± "
            f"{np.std([run.evaluation[f'f_{t}'][-1] for _, run in group], ddof=1):.2f}" for t in TOYS) + " |")
    print("\n## Share of trials per toy and per strategy (%, mean ± std; each run's cubes share)\n")
    print("| condition | " + " | ".join(TOYS) + " | " + " | ".join(STRATEGIES) + " | cubes, each run |")
    print("|---|" + "---|" * (len(TOYS) + len(STRATEGIES) + 1))
    for (algorithm, teacher), group in runs.items():
        toys = np.array([[np.mean([r["outcome"]["toy"] == t for r in run.records]) for t in TOYS] for _, run in group])
        strategies = np.array([[np.mean([r["strategy"] == s for r in run.records]) for s in STRATEGIES]
                               for _, run in group])
        cells = [f"{100 * m:.0f} ± {100 * d:.0f}" for m, d in zip(toys.mean(0), toys.std(0, ddof=1))]
        cells += [f"{100 * m:.0f} ± {100 * d:.0f}" for m, d in zip(strategies.mean(0), strategies.std(0, ddof=1))]
        cubes = ", ".join(f"{100 * v:.0f}" for v in toys[:, TOYS.index("cubes")])
        print(f"| {algorithm}, {teacher} | " + " | ".join(cells) + f" | {cubes} |")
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
