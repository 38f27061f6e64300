"""IncSFA (drake_curio.learning.sfa), printed: samples needed on the synthetic
streams that benchmarks/peers/mdp_incsfa.py gives MDP's IncSFANode, and the
cost per sample on a 2 x 75 x 100 input (the source's two eye images) with
10, 20 and 50 whitened components, against the floor of one K x 15000
matrix-vector product plus one rank-1 update on one BLAS thread, as IncSFA
runs (target: at most 3x the floor, 0.3 ms, at 20 components).

    python benchmarks/incsfa.py
"""

import time

import numpy as np
from scipy.linalg.blas import dger
from peers.mdp_incsfa import learning_curve, samples_to, streams

from drake_curio.learning.sfa import IncSFA, _threadpools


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
    print("ms per sample, 2 x 75 x 100 input: IncSFA in float64 and float32, the floor (float64), ratios")
    for K in (10, 20, 50):
        costs = []
        for dtype in ("float64", "float32"):
            sfa = IncSFA(whitening_components=K, variance_kept=1.0, dtype=dtype, random_state=0)
            sfa.partial_fit(images[:K + 5])
            costs.append(per_sample_ms(lambda k, sfa=sfa: sfa.partial_fit(images[100 + k % 300][None]), 300))
        V, u = rng.normal(size=(K, images.shape[1])), images[0]

        def floor(k, V=V, u=u):
            a = V @ u
            dger(1e-9, u, a, a=V.T, overwrite_a=True)  # V += 1e-9 a u^T in place (V.T is Fortran-ordered)

        with _threadpools().limit(limits=1, user_api="blas"):  # as IncSFA runs
            bound = per_sample_ms(floor, 300)
        print(f"  {K:3d} whitened components: {costs[0]:6.3f} / {costs[1]:6.3f} ms, floor {bound:6.3f} ms, "
              f"ratio {costs[0] / bound:4.1f} / {costs[1] / bound:4.1f}")


if __name__ == "__main__":
    main()
