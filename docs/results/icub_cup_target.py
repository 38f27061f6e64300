"""What the first target option of a finished CCSA run on the iCub cup
learnt, printed from its checkpoint: the largest entries of its reward
model (eq. 13) in each discretised feature state, with the node, the
action and how often it was tried; the hand's nodes at the cup's
restorations after the freeze (the source's Fig. 9c: the experimenter
put the cup back only with the hand far East); and the option's policy at
the cup's four neighbours.

    python docs/results/icub_cup_target.py RUN_DIR
"""

import argparse
import json
from pathlib import Path

import numpy as np

from drake_curio.experiments.icub_cup.figures import model_figures
from drake_curio.experiments.icub_cup.systems import ACTIONS
from drake_curio.files import EPISODES_FILE
from drake_curio.runner.learning_run import restored_run

ROWS = 5
"""The roadmap's rows: node (i, j) is abstracted state i * ROWS + j."""


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("run", type=Path)
    parser.add_argument("--figures", type=Path)
    args = parser.parse_args()
    agent = restored_run(args.run).agent.agent
    if args.figures:
        for path in model_figures(agent, args.figures):
            print(f"wrote {path}")
    if not agent.targets:
        print("no target option was made")
        return
    target = agent.targets[0]
    R, actions = target.R, target.R.shape[1]
    for feature in range(target.feature_states):
        part = R[feature::target.feature_states]
        best = np.argsort(part.ravel())[::-1][:4]
        cells = []
        for k in best:
            state, action = divmod(int(k), actions)
            tried = int(target.counts[state * target.feature_states + feature, action].sum())
            cells.append(f"node {divmod(state, ROWS)} {ACTIONS[action]} {part.ravel()[k]:.3f} (tried {tried})")
        print(f"feature state {feature}: mean reward {part.mean():.4f}; largest: " + "; ".join(cells))
    records = [json.loads(line) for line in (args.run / EPISODES_FILE).open()]
    frozen = next(k for k, r in enumerate(records) if r.get("misfa") and r["misfa"].get("frozen"))
    ups = [k for k in range(frozen + 1, len(records)) if records[k - 1]["down"] and not records[k]["down"]]
    print(f"restorations after the freeze: {len(ups)}, the hand at " + ", ".join(str(tuple(records[k]["node"]))
                                                                              for k in ups))
    neighbours = [(6, 3), (7, 2), (8, 3), (7, 4)]
    print("policy at the cup's neighbours (feature state 0 / 1): " + "; ".join(
        f"{n}: " + " / ".join(ACTIONS[target.policy[(n[0] * ROWS + n[1]) * target.feature_states + f]]
                              for f in range(target.feature_states)) for n in neighbours))


if __name__ == "__main__":
    main()
