"""Toy stepwise agent and world shared by tests/learning and tests/systems
(tests/ is on the import path through its conftest)."""

import numpy as np


class Recorder:
    """A toy stepwise agent: commands the sensation's negative, predicts s + m,
    and records every observe call."""

    def __init__(self):
        self.observed = []

    def act(self, s):
        return -np.asarray(s)[:1], np.asarray(s) - np.asarray(s)[:1]

    def observe(self, s, m, s_predicted, s_observed):
        self.observed.append((np.array(s), np.array(m), np.array(s_predicted), np.array(s_observed)))

    def state(self):
        return {"observed": len(self.observed)}, {}

    def restore(self, values, arrays):
        raise NotImplementedError


class Drift:
    """A toy world: s moves by m, and drifts by +1 in its second coordinate."""

    def __init__(self):
        self.s = np.array([1.0, 0.0])

    def sense(self):
        return self.s.copy()

    def act(self, m):
        self.s = self.s + np.r_[m, 1.0]
