"""Why Curious Dr. MISFA's error stays at 0.4-0.8 per ROC node on the
iCub-cup images: the slow feature's drift while IncSFA learns, measured on
a recorded random-walk stream (2000 steps, the cup toppled by the hand's
hull: ``--observations`` from ``drake-curio run icub-cup --policy
random-walk``, saved as X, node, tilt).  Printed per IncSFA setting (its
MCA rate, its whitened components K):

* the online ROC error per node over the last 500 samples (what MISFA reads);
* the within-node spread of the online y over the last 1000 samples (every
  visit to a node sees the same arm pose, so a feature of the scene would
  repeat there, up to the cup's state), beside its overall spread;
* the same spread with the final weights applied to every sample (no drift).

    python docs/results/icub_cup_drift.py --observations OBS.npz
"""

import argparse

import numpy as np

from drake_curio.learning.roc import RocEstimator
from drake_curio.learning.sfa import IncSFA


def within_node_std(y, nodes):
    return float(np.mean([y[nodes == n].std() for n in np.unique(nodes) if np.sum(nodes == n) > 3]))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--observations", required=True)
    args = parser.parse_args()
    data = np.load(args.observations)
    X, nodes = data["X"], data["node"].astype(int)
    n_states = 50
    print(f"{len(X)} samples of {X.shape[1]} values; {len(np.unique(nodes))} nodes visited")
    print("| MCA rate | K | online xi per node, last 500 | online y: within-node std / overall std (last 1000) "
          "| final weights: within-node std / overall std |")
    print("|---|---|---|---|---|")
    for rate in (0.1, 0.03, 0.01):
        for K in (5, 20):
            sfa = IncSFA(whitening_components=K, mca_rate=rate, dtype="float32", random_state=0)
            roc = RocEstimator(n_states, 1)
            ys, xis = [], []
            for k, (x, s) in enumerate(zip(X, nodes)):
                sfa.partial_fit(x[None])
                y = sfa.transform(x[None])[0]
                xi = roc.update(s, y) / n_states if k >= 200 else roc.error / n_states
                ys.append(y[0])
                xis.append(xi)
            ys = np.array(ys)
            late = slice(len(X) - 1000, None)
            y_final = sfa.transform(X)[:, 0]
            print(f"| {rate} | {K} | {np.mean(xis[-500:]):.3f} | {within_node_std(ys[late], nodes[late]):.2f} / "
                  f"{ys[late].std():.2f} | {within_node_std(y_final[late], nodes[late]):.2f} / "
                  f"{y_final[late].std():.2f} |", flush=True)


if __name__ == "__main__":
    main()
