"""MDP's IncSFANode, the only maintained IncSFA, on the streams of
benchmarks/incsfa.py, printed: the peer's side of the IncSFA comparison in
docs/results/icub-cup.md.

MDP 3.6 imports with NumPy < 1.24 only, so it runs in an environment of its
own, for example:

    python3.11 -m venv /tmp/vmdp && /tmp/vmdp/bin/pip install MDP scipy future "numpy<1.24"
    /tmp/vmdp/bin/python benchmarks/peers/mdp_incsfa.py

Without MDP the script says so and exits 0.  ``streams`` (numpy only) is
shared with benchmarks/incsfa.py, so both sides see the same data.
"""

from __future__ import annotations

import sys
import time

import numpy as np


def quadratic(X: np.ndarray) -> np.ndarray:
    columns = [X] + [(X[:, i] * X[:, j])[:, None] for i in range(X.shape[1]) for j in range(i, X.shape[1])]
    return np.hstack(columns)


def streams() -> dict[str, tuple[np.ndarray, np.ndarray, int]]:
    """name -> (inputs X (n, I), the slowest source (n,), whitened components)."""
    out = {}
    t = np.linspace(0, 40 * np.pi, 20_000)
    out["classic (sin t + cos^2 11t, cos 11t; quadratic)"] = (
        quadratic(np.c_[np.sin(t) + np.cos(11 * t) ** 2, np.cos(11 * t)]), np.sin(t), 5)
    rng = np.random.default_rng(1)
    t = np.linspace(0, 200 * np.pi, 10_000)
    sources = np.c_[np.sin(t), np.sin(7 * t + 1), np.sin(13 * t + 2), np.cos(17 * t)]
    out["4 sines mixed"] = (sources @ rng.normal(size=(4, 4)) + 5.0, sources[:, 0], 4)
    rng = np.random.default_rng(2)
    t = np.linspace(0, 200 * np.pi, 12_000)
    sources = np.c_[np.sin(t), np.sin(5 * t), np.sin(9 * t + 1), np.sign(np.sin(23 * t)), rng.normal(size=len(t))]
    out["5 sources in 40 inputs, 8 whitened"] = (
        sources @ rng.normal(size=(5, 40)) + 0.01 * rng.normal(size=(len(t), 40)), sources[:, 0], 8)
    return out


def learning_curve(partial_fit, transform, X, slow, chunk: int = 500) -> list[tuple[int, float]]:
    """(samples trained on, |r| of the first output with the slow source)."""
    curve = []
    for start in range(0, len(X), chunk):
        partial_fit(X[start:start + chunk])
        y = np.ravel(transform(X)[:, 0])
        curve.append((start + chunk, abs(float(np.corrcoef(y, slow)[0, 1]))))
    return curve


def samples_to(curve, level: float = 0.9) -> str:
    """Samples after which |r| stays above ``level`` to the end."""
    for k, (n, _) in enumerate(curve):
        if all(r > level for _, r in curve[k:]):
            return str(n)
    return "never"


def main() -> int:
    try:
        import mdp
    except Exception as error:
        print(f"MDP is not importable here ({type(error).__name__}: {error}); skipped (see the module docstring).")
        return 0
    print(f"MDP {mdp.__version__} IncSFANode (eps = 0.1): samples until |r| > 0.9 stays, |r| at the end")
    for name, (X, slow, K) in streams().items():
        node = mdp.nodes.IncSFANode(eps=0.1, whitening_output_dim=K, output_dim=1, numx_rng=mdp.numx_rand.RandomState(0))
        curve = learning_curve(node.train, node.execute, X, slow)
        print(f"  {name:44s} {samples_to(curve):>6s} {curve[-1][1]:6.3f}")
    print("ms per sample, 2 x 75 x 100 input")
    rng = np.random.default_rng(0)
    X = rng.uniform(size=(60, 15_000))
    for K in (10, 20, 50):
        node = mdp.nodes.IncSFANode(eps=0.1, whitening_output_dim=K, output_dim=1)
        node.train(X[:10])
        began = time.perf_counter()
        node.train(X[10:])
        print(f"  {K:3d} whitened components: {1000 * (time.perf_counter() - began) / 50:7.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
