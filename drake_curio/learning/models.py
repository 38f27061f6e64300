"""Sensorimotor models over the episodic memory, and goal-directed action
optimisation (seed 003 Sec. III-B.2, used by seed 001's SAGG-RIAC strategy).

* :func:`inverse_nearest`: the nearest-neighbour inverse model, the policy
  whose stored outcome is closest to the goal.
* :class:`LocalLinearModel`: locally weighted linear regression with a
  Gaussian kernel (seed 003: "locally weighted learning with a gaussian
  kernel", after Atkeson, Moore and Schaal): around a policy theta_c, fit
  omega ~ A (theta - theta_c) + b on the k nearest stored policies with
  weights exp(-d^2 / 2 h^2), h the median neighbour distance, with a small
  ridge term so fewer neighbours than dimensions still give a model.
* :func:`optimise_towards`: Nelder-Mead on the forward model inside a trust
  region of radius ``radius`` around the start policy.
* :func:`trust_region_step`: the same problem with a hard trust region,
  solved in closed form: the least-squares step of the linear model,
  shortened onto the trust region's sphere by the Levenberg-Marquardt
  parameter where it is longer (Nocedal and Wright, Numerical Optimization,
  Sec. 4.3), coordinates that would leave the policy box held on its faces.
* :func:`into_box`: a policy outside [0, 1]^dim reflected back into it;
  Nelder-Mead evaluates every vertex at its reflection, so the policy it
  returns is the one it minimised, not one clipped onto a face or corner.
* :func:`nelder_mead`: the simplex method of Nelder and Mead (1965) with the
  standard coefficients (reflection 1, expansion 2, contraction 1/2, shrink
  1/2), step for step the algorithm of scipy.optimize's "Nelder-Mead" with
  its xatol / fatol / maxfev stopping rules, without its per-evaluation
  wrapping: the same iterates to the last bit (tested), in less time.
"""

from __future__ import annotations

import math

import numpy as np
from drake_curio.learning.memory import EpisodicMemory


def inverse_nearest(memory: EpisodicMemory, space: str, goal) -> tuple[np.ndarray, float] | None:
    """(theta, distance) of the stored outcome nearest to ``goal``, or None."""
    distances, ids = memory.outcomes[space].nearest(goal, k=1)
    if len(ids) == 0:
        return None
    return memory.theta(ids[0]).copy(), float(distances[0])


class LocalLinearModel:
    def __init__(self, memory: EpisodicMemory, space: str, centre, k: int = 40, ridge: float = 1e-3):
        self.centre = np.asarray(centre, dtype=float)
        distances, ids = memory.policies[space].nearest(self.centre, k=k)
        if len(ids) == 0:
            raise ValueError(f"LocalLinearModel: no stored outcome in {space}")
        index = memory.outcomes[space]
        rows = np.searchsorted(index.ids, ids)
        outcomes = index.points[rows]
        thetas = memory.thetas[ids] - self.centre
        h = max(float(np.median(distances)), 1e-6)
        w = np.exp(-(distances**2) / (2 * h * h))
        X = np.hstack([thetas, np.ones((len(ids), 1))]) * np.sqrt(w)[:, None]
        Y = outcomes * np.sqrt(w)[:, None]
        gram = X.T @ X + ridge * np.eye(X.shape[1])
        self.coefficients = np.linalg.solve(gram, X.T @ Y)  # (dim + 1, task dim)

    def predict(self, theta) -> np.ndarray:
        return (np.asarray(theta) - self.centre) @ self.coefficients[:-1] + self.coefficients[-1]


def optimise_towards(model: LocalLinearModel, goal, radius: float = 0.05, maxfev: int = 150) -> np.ndarray:
    """The policy in [0, 1]^dim near ``model.centre`` whose predicted outcome
    is closest to ``goal``: Nelder-Mead on ||M(theta) - goal||^2 plus a
    penalty 10 (||theta - centre|| - radius)^2 outside the trust region,
    every point evaluated at its reflection into the box (:func:`into_box`),
    which is also what is returned: the policy executed is the one whose
    value was minimised, never a clipped one."""
    centre = model.centre
    slope = model.coefficients[:-1]
    offset = model.coefficients[-1] - np.asarray(goal, dtype=float)

    def objective(theta):
        # Evaluated ~maxfev times per execution: kept to a few array operations.
        if theta.min() < 0.0 or theta.max() > 1.0:
            theta = into_box(theta)
        step = theta - centre
        error = step @ slope + offset
        value = float(error @ error)
        outside = math.sqrt(float(step @ step)) - radius
        if outside > 0.0:
            value += 10.0 * outside * outside
        return value

    simplex = np.vstack([centre, centre + np.eye(len(centre)) * radius / 2])
    return into_box(nelder_mead(objective, simplex, maxfev, xatol=1e-4, fatol=1e-8))


def into_box(theta) -> np.ndarray:
    """``theta`` reflected into [0, 1] coordinate by coordinate (x < 0 -> -x,
    x > 1 -> 2 - x, the period-2 fold for far points)."""
    folded = np.mod(np.asarray(theta, dtype=float), 2.0)
    return np.where(folded > 1.0, 2.0 - folded, folded)


def trust_region_step(model: LocalLinearModel, goal, radius: float = 0.05) -> np.ndarray:
    """argmin ||A s + b - goal|| over steps ||s|| <= radius from
    ``model.centre`` with the policy in [0, 1]^dim (A, b: the model's slope
    and offset).  The trust-region subproblem is solved in closed form
    (``_trust_region_subproblem``); coordinates the step would take out
    of the box are held on their face and the rest solved again (at most
    dim passes), so the policy is feasible without being clipped."""
    slope = model.coefficients[:-1]  # (policy dim, task dim): predicted = s @ slope + offset
    error = model.coefficients[-1] - np.asarray(goal, dtype=float)
    centre = model.centre
    free = np.ones(len(centre), dtype=bool)
    step = np.zeros(len(centre))
    for _ in range(len(centre)):
        fixed_error = error + step[~free] @ slope[~free]
        left = math.sqrt(max(radius**2 - float(step[~free] @ step[~free]), 0.0))
        step[free] = _trust_region_subproblem(slope[free], fixed_error, left)
        theta = centre + step
        out = free & ((theta < 0.0) | (theta > 1.0))
        if not out.any():
            break
        step[out] = np.clip(theta[out], 0.0, 1.0) - centre[out]  # held on the face
        free &= ~out
    return np.clip(centre + step, 0.0, 1.0)  # rounding only


RANK_TOLERANCE = 1e-8
"""Directions of the slope whose singular value is below this share of the
largest are left out (the ridge term's noise, not the data's)."""


def _trust_region_subproblem(slope: np.ndarray, error: np.ndarray, radius: float) -> np.ndarray:
    """argmin ||s @ slope + error|| over ||s|| <= radius.  With slope^T =
    U S V^T (thin SVD), the step of damping lam is s(lam) = -U diag(S / (S^2
    + lam)) V^T error; lam = 0 (the minimum-norm least-squares step) where it
    fits, otherwise the lam > 0 with ||s(lam)|| = radius, by Newton's method
    on 1/radius - 1/||s(lam)|| (Nocedal and Wright, Numerical Optimization,
    Alg. 4.3)."""
    if slope.shape[0] == 0 or radius <= 0.0:
        return np.zeros(slope.shape[0])
    u, singular, vt = np.linalg.svd(slope, full_matrices=False)
    keep = singular > max(RANK_TOLERANCE * float(singular.max(initial=0.0)), 1e-12)
    if not keep.any():
        return np.zeros(slope.shape[0])  # a flat model: no direction improves the prediction
    u, singular, projected = u[:, keep], singular[keep], (vt @ error)[keep]
    weights = projected / singular
    if float(np.linalg.norm(weights)) > radius:
        lam = 0.0
        for _ in range(50):
            weights = singular * projected / (singular**2 + lam)
            norm = float(np.linalg.norm(weights))
            if abs(norm - radius) <= 1e-10 * radius:
                break
            derivative = -float(np.sum(weights**2 / (singular**2 + lam))) / norm  # d||s||/d lam
            lam = max(lam - (norm - radius) / radius * norm / derivative, 0.0)
        weights = weights * min(1.0, radius / max(float(np.linalg.norm(weights)), 1e-300))
    return -u @ weights


def nelder_mead(objective, simplex, maxfev: int, xatol: float = 1e-4, fatol: float = 1e-4) -> np.ndarray:
    """Minimise ``objective`` from the ``simplex`` (N + 1, N) by at most
    ``maxfev`` evaluations; stops when every vertex lies within ``xatol``
    (each coordinate) of the best and every value within ``fatol`` of its
    value.  Returns the best vertex (module docstring)."""
    sim = np.array(simplex, dtype=float)
    n = sim.shape[1]
    fsim = np.full(n + 1, np.inf)
    calls = 0

    def f(x):
        nonlocal calls
        if calls >= maxfev:
            raise _OutOfEvaluations
        calls += 1
        return objective(x)

    try:
        for k in range(n + 1):
            fsim[k] = f(sim[k])
    except _OutOfEvaluations:
        pass
    order = np.argsort(fsim)
    sim, fsim = sim[order], fsim[order]
    while calls < maxfev:
        try:
            if np.max(np.abs(sim[1:] - sim[0])) <= xatol and np.max(np.abs(fsim[0] - fsim[1:])) <= fatol:
                break
            xbar = np.add.reduce(sim[:-1], 0) / n
            xr = 2.0 * xbar - 1.0 * sim[-1]  # reflection
            fxr = f(xr)
            if fxr < fsim[0]:
                xe = 3.0 * xbar - 2.0 * sim[-1]  # expansion
                fxe = f(xe)
                sim[-1], fsim[-1] = (xe, fxe) if fxe < fxr else (xr, fxr)
            elif fxr < fsim[-2]:
                sim[-1], fsim[-1] = xr, fxr
            else:
                shrink = False
                if fxr < fsim[-1]:
                    xc = 1.5 * xbar - 0.5 * sim[-1]  # outside contraction
                    fxc = f(xc)
                    if fxc <= fxr:
                        sim[-1], fsim[-1] = xc, fxc
                    else:
                        shrink = True
                else:
                    xcc = 0.5 * xbar + 0.5 * sim[-1]  # inside contraction
                    fxcc = f(xcc)
                    if fxcc < fsim[-1]:
                        sim[-1], fsim[-1] = xcc, fxcc
                    else:
                        shrink = True
                if shrink:
                    for j in range(1, n + 1):
                        sim[j] = sim[0] + 0.5 * (sim[j] - sim[0])
                        fsim[j] = f(sim[j])
        except _OutOfEvaluations:
            pass
        order = np.argsort(fsim)
        sim, fsim = sim[order], fsim[order]
    return sim[0]


class _OutOfEvaluations(Exception):
    """The evaluation budget is spent (inside :func:`nelder_mead`)."""
