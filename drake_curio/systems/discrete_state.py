"""A Diagram's discrete state as JSON values, for a world's checkpoint: every
group of a root context as a list of floats, and setting them back after
checking that they fit (one ValueError line otherwise)."""

from __future__ import annotations

import numpy as np


def discrete_groups(context) -> list[list[float]]:
    discrete = context.get_discrete_state()
    return [discrete.get_vector(i).CopyToVector().tolist() for i in range(discrete.num_groups())]


def set_discrete_groups(context, groups) -> None:
    """Set every discrete group of ``context`` to ``groups`` (as
    :func:`discrete_groups` read them from a context of the same Diagram)."""
    sizes = [context.get_discrete_state().get_vector(i).size() for i in range(context.num_discrete_state_groups())]
    try:
        arrays = [np.asarray(group, dtype=float) for group in groups]
    except (TypeError, ValueError):
        arrays = []
    if [a.shape for a in arrays] != [(n,) for n in sizes] or not all(np.isfinite(a).all() for a in arrays):
        raise ValueError(f"the world state's discrete groups are not {len(sizes)} finite vectors of sizes {sizes}")
    for i, group in enumerate(arrays):
        context.SetDiscreteState(i, group)
