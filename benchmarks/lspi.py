"""Model-based LSPI at the sizes CCSA's options reach on the iCub cup
(50 abstracted states x 2^d discretised feature states, d = 0 .. 3; 6
actions), printed: the tabular evaluation over states (``lspi_model``'s
default) against LSTD-Q with explicit tabular features over (state,
action) pairs, on the same estimated models (tests/learning/test_lspi.py's
``random_model``: counts on a fifth of the pairs, the rest untried and
tied).  Per size: solves per second of each, their ratio, the share of
states where the two policies agree, the share where they differ by a
tie (|Q| equal within 1e-9), and the largest difference in Q.

With ``--runs DIR ...`` (finished or stopped CCSA runs on the iCub cup),
the same on every option's and target option's model as the run's
checkpoint holds it, with each policy's regret against value iteration
(the largest V*(s) - Q*(s, pi(s))).

    python benchmarks/lspi.py [--repeat 3] [--runs DIR ...]
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "learning"))
from test_lspi import random_model  # noqa: E402

from drake_curio.learning.lspi import lspi_model, tabular, value_iteration  # noqa: E402

ACTIONS = 6
GAMMA = 0.95


def rate(repeat: int, *args, **kwargs) -> tuple[float, tuple]:
    """Solves per second of lspi_model(*args, **kwargs), and its result."""
    began = time.perf_counter()
    for _ in range(repeat):
        out = lspi_model(*args, **kwargs)
    return repeat / (time.perf_counter() - began), out


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--runs", type=Path, nargs="*", default=[])
    args = parser.parse_args()
    if args.runs:
        checkpoints(args.runs)
        return
    print("| states | tabular solves/s | LSTD-Q solves/s | ratio | iterations (tabular, LSTD-Q) | policies agree"
          " | differ by a tie | max abs dQ |")
    print("|---|---|---|---|---|---|---|---|")
    for S in (50, 100, 200, 400):
        P, R = random_model(S, ACTIONS, S, tried=0.2)
        fast_rate, (fast, Q_fast, fast_iterations) = rate(args.repeat, P, R, GAMMA)
        repeat = args.repeat if S <= 200 else 1
        slow_rate, (slow, Q_slow, slow_iterations) = rate(repeat, P, R, GAMMA, phi=tabular(S, ACTIONS))
        rows = np.arange(S)
        differ = fast != slow
        tie = differ & np.isclose(Q_fast[rows, fast], Q_fast[rows, slow], rtol=0, atol=1e-9)
        print(f"| {S} | {fast_rate:.1f} | {slow_rate:.2f} | {fast_rate / slow_rate:.0f} | {fast_iterations}, "
              f"{slow_iterations} | {1 - differ.mean():.3f} | {tie.mean():.3f} | {np.abs(Q_fast - Q_slow).max():.1e} |")


def run_models(directory: Path):
    """(name, P, R, gamma) of every option and target option of a CCSA
    run's checkpoint, as each solves them."""
    from drake_curio.runner.learning_run import restored_run

    agent = restored_run(directory).agent.agent
    for k, target in enumerate(agent.targets):
        yield f"target option {k + 1}", target.transition_model(), target.R, target.gamma
    for k, option in enumerate(agent.options):
        if option.exploration is not None:  # None: a random walk, which solves nothing
            yield f"option {k + 1}", *option.exploration.model(), option.exploration.gamma


def checkpoints(runs) -> None:
    print("| run | model | states | iterations (tabular, LSTD-Q) | policies agree | regret (tabular, LSTD-Q) |")
    print("|---|---|---|---|---|---|")
    for directory in runs:
        for name, P, R, gamma in run_models(directory):
            fast, _, fast_iterations = lspi_model(P, R, gamma)
            slow, _, slow_iterations = lspi_model(P, R, gamma, phi=tabular(*R.shape))
            _, Q_star = value_iteration(P, R, gamma)
            rows, V = np.arange(R.shape[0]), Q_star.max(axis=1)
            print(f"| {directory.name} | {name} | {R.shape[0]} | {fast_iterations}, {slow_iterations} | "
                  f"{np.mean(fast == slow):.3f} | {(V - Q_star[rows, fast]).max():.1e}, "
                  f"{(V - Q_star[rows, slow]).max():.1e} |")


if __name__ == "__main__":
    main()
