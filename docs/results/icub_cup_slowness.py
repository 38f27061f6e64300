"""Why the topple is not the slowest feature of the random walk's eye
images (docs/results/icub-cup.md), printed: records ``--steps`` random-walk
steps of the icub-cup world (the observation, the cup's tilt, the node),
then compares the slowness (mean squared derivative of the standardised
signal) of the causes -- the cup toppled or not, the hand's node across (i)
and away (j) -- and the batch SFA solution on the leading principal
components of the images: which cause each of the three slowest features
follows, over all steps and within each node (the ROC nodes' view).
"Cup down" is the experimenter's criterion (toppled past 45 degrees or
displaced by more than 10 cm).  ``--delay LOW,HIGH`` sets the
experimenter's delay before it stands the cup up again (seconds; default
the world's), ``--former`` measures the former world
(IcubCupConfig.former), ``--mode`` the fidelity mode; beside the
measured slowness of "cup down", the two-state estimate 2 (1 / L_up + 1 /
L_down) from its phases' mean lengths in steps (for the cup to be slower
than the hand, both phases must last long).

``--incsfa`` then runs the learner's IncSFA (one slow feature, float32,
as the CCSA agent's modules) over the same images in their order, for MCA
rates 0.1 and 0.01 and at most 5, 10 or 20 whitened components, and
prints which cause its online output (the last third of the samples)
and its final weights (all samples) follow: what the learner finds beside
what batch SFA finds.

    python docs/results/icub_cup_slowness.py [--steps 1500] [--seed 1] [--delay 60,120] [--former] [--mode fast]
                                             [--incsfa]
"""

import argparse
import dataclasses as dc

import numpy as np

from drake_curio.experiments.icub_cup.analysis import correlation, phase_lengths, within_groups
from drake_curio.experiments.icub_cup.systems import ACTIONS
from drake_curio.experiments.icub_cup.world import IcubCupConfig, build_icub_cup, experimenter_event, grasp_event, step


def record(steps: int, config: IcubCupConfig):
    world = build_icub_cup(config)
    seed = config.seed
    events = [grasp_event(world), experimenter_event(world)]
    rng = np.random.default_rng((seed, 7))
    step(world, "Hand-open", events)
    context = world.simulator.get_context()
    X, down, node = [], [], []
    for _ in range(steps):
        step(world, int(rng.integers(len(ACTIONS))), events)
        X.append(world.diagram.GetOutputPort("observation").Eval(context).copy())
        down.append(world.experimenter.cup_down(world.cup_pose()))
        node.append(int(world.diagram.GetOutputPort("abstracted_state").Eval(context)[0]))
    return np.array(X), np.array(down, dtype=float), np.array(node)


def slowness(s: np.ndarray) -> float:
    s = (s - s.mean()) / s.std()
    return float(np.mean(np.diff(s) ** 2))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=1500)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--delay", default=None, help="the experimenter's delay LOW,HIGH in seconds")
    parser.add_argument("--former", action="store_true", help="the former world (IcubCupConfig.former)")
    parser.add_argument("--mode", default="dynamic", help="dynamic (default) or fast")
    parser.add_argument("--incsfa", action="store_true", help="also the learner's IncSFA on the same images")
    args = parser.parse_args()
    config = (IcubCupConfig.former if args.former else IcubCupConfig)(seed=args.seed, mode=args.mode)
    if args.delay:
        config = dc.replace(config, experimenter_delay=tuple(float(v) for v in args.delay.split(",")))
    delay = config.experimenter_delay
    X, down, node = record(args.steps, config)
    i, j = node // 5, node % 5
    up_length, down_length = phase_lengths(down > 0)
    print(f"{'former' if args.former else 'this'} world, {args.mode} mode: {args.steps} steps, experimenter's delay "
          f"{delay[0]:g}-{delay[1]:g} s, cup down {100 * down.mean():.1f} % "
          f"of them, {int(np.sum(np.diff(down) > 0))} falls; mean phases: up {up_length:.1f}, down {down_length:.1f} steps")
    print(f"slowness of the causes: cup down {slowness(down):.3f} (two-state estimate "
          f"{2 * (1 / up_length + 1 / down_length):.3f}), hand across (i) {slowness(i):.3f}, "
          f"hand away (j) {slowness(j):.3f}  (smaller is slower)")
    centred = X - X.mean(axis=0)
    U, S, _ = np.linalg.svd(centred, full_matrices=False)
    share = np.cumsum(S**2) / np.sum(S**2)
    print(f"principal components for 99 % of the image variance: {int(np.searchsorted(share, 0.99)) + 1}")
    print(f"{'PCs':>5s} {'feature':>8s} {'slowness':>9s} {'r down':>7s} {'r i':>5s} {'r j':>5s} {'r down within nodes':>20s}")
    for k in (10, 50, 135):
        Z = U[:, :k] * np.sqrt(len(X))
        values, vectors = np.linalg.eigh(np.cov(np.diff(Z, axis=0).T))
        for f in range(3):
            y = Z @ vectors[:, f]
            within = correlation(within_groups(y, node), within_groups(down, node))
            print(f"{k:5d} {f:8d} {values[f]:9.3f} {correlation(y, down):7.2f} {correlation(y, i):5.2f} "
                  f"{correlation(y, j):5.2f} {within:20.2f}")
    if args.incsfa:
        incsfa(X, down, node)


def incsfa(X: np.ndarray, down: np.ndarray, node: np.ndarray) -> None:
    from drake_curio.learning.sfa import IncSFA

    i = node // 5
    late = slice(2 * len(X) // 3, None)
    print("IncSFA (one slow feature): |r| of the online output over the last third, then of the final weights "
          "over all samples")
    print(f"{'MCA rate':>8s} {'K':>3s} {'K_eff':>5s} | {'online: down':>12s} {'within':>6s} {'i':>5s} | "
          f"{'final: down':>11s} {'within':>6s} {'i':>5s}")
    for rate in (0.1, 0.01):
        for k in (5, 10, 20):
            sfa = IncSFA(whitening_components=k, mca_rate=rate, dtype="float32", random_state=0)
            online = np.array([sfa.partial_fit(x[None]).transform(x[None])[0, 0] for x in X])
            final = sfa.transform(X)[:, 0]
            cells = []
            for y, part in ((online[late], late), (final, slice(None))):
                within = correlation(within_groups(y, node[part]), within_groups(down[part], node[part]))
                cells += [correlation(y, down[part]), within, correlation(y, i[part])]
            print(f"{rate:8g} {k:3d} {sfa.whitening_dimension_:5d} | {cells[0]:12.2f} {cells[1]:6.2f} {cells[2]:5.2f} | "
                  f"{cells[3]:11.2f} {cells[4]:6.2f} {cells[5]:5.2f}")


if __name__ == "__main__":
    main()
