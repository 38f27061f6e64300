"""IncSFA (drake_curio.learning.sfa), printed: samples needed on the synthetic
streams that benchmarks/peers/mdp_incsfa.py gives MDP's IncSFANode, and the
cost per sample on a 2 x 75 x 100 input (the source's two eye images) with
10, 20 and 50 whitened components, against the floor of one K x 15000
matrix-vector product plus one rank-1 update (target: at most 3x the floor,
0.3 ms, at 20 components).

    python benchmarks/incsfa.py
"""

import time

import numpy as np
from peers.mdp_incsfa import learning_curve, samples_to, streams

from drake_curio.learning.sfa import IncSFA


def per_sample_ms(step, repeats: int) -> float:
    began = time.perf_counter()
    for k in range(repeats):
        step(k)
    return 1000 * (time.perf_counter() - began) / repeats


def main() -> None:
    print("IncSFA (mca_rate 0.1, amnesic 0.4): samples until |r| > 0.9 stays, |r| at the end")
    for name, (X, slow, K) in streams().items():
        sfa = IncSFA(whitening_components=K, random_state=0)
        curve = learning_curve(sfa.partial_fit, sfa.transform, X, slow)
        print(f"  {name:44s} {samples_to(curve):>6s} {curve[-1][1]:6.3f}")
    rng = np.random.default_rng(0)
    images = rng.uniform(size=(400, 2 * 75 * 100))
    print("ms per sample, 2 x 75 x 100 input: IncSFA, the floor, their ratio")
    for K in (10, 20, 50):
        sfa = IncSFA(whitening_components=K, variance_kept=1.0, random_state=0).partial_fit(images[:K + 5])
        ours = per_sample_ms(lambda k: sfa.partial_fit(images[100 + k % 300][None]), 300)
        V, u = rng.normal(size=(K, images.shape[1])), images[0]

        def floor(k):
            a = V @ u
            V[:] += np.outer(a * 1e-9, u)  # one rank-1 update in place

        bound = per_sample_ms(floor, 300)
        print(f"  {K:3d} whitened components: {ours:6.3f} ms, floor {bound:6.3f} ms, ratio {ours / bound:4.1f}")


if __name__ == "__main__":
    main()
