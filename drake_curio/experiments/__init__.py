"""The experiments, by name.

Built-in experiments are packages of this one; another installed package adds
its own through the entry-point group ``drake_curio.experiments``, each entry
``name = "package.module:EXPERIMENT"`` naming an
:class:`~drake_curio.experiments.base.Experiment` instance::

    [project.entry-points."drake_curio.experiments"]
    my-world = "my_package.world:EXPERIMENT"

:func:`register` adds one in this process (tests, notebooks).  Experiments
are imported when first asked for, so listing names imports no simulator.
"""

from __future__ import annotations

import importlib
from importlib.metadata import entry_points

from drake_curio.experiments.base import Experiment

ENTRY_POINT_GROUP = "drake_curio.experiments"
BUILT_IN = {
    "poppy-tablet": "drake_curio.experiments.poppy_tablet.experiment:EXPERIMENT",
    "planar-arm": "drake_curio.experiments.planar_arm.experiment:EXPERIMENT",
    "icub-cup": "drake_curio.experiments.icub_cup.experiment:EXPERIMENT",
    "playroom-static": "drake_curio.experiments.playroom.experiment:STATIC",
    "playroom-toy": "drake_curio.experiments.playroom.experiment:TOY",
    "icub-toys": "drake_curio.experiments.icub_toys.experiment:EXPERIMENT",
    "fishing-rod": "drake_curio.experiments.fishing_rod.experiment:EXPERIMENT",
}
_registered: dict[str, Experiment] = {}
_loaded: dict[str, Experiment] = {}


class UnknownExperiment(ValueError):
    """A name no experiment has; the message lists the valid ones."""


def _sources() -> dict[str, str]:
    found = {ep.name: ep.value for ep in entry_points(group=ENTRY_POINT_GROUP)}
    return {**found, **BUILT_IN}


def names() -> list[str]:
    return sorted(set(_sources()) | set(_registered))


def register(experiment: Experiment) -> Experiment:
    """Add ``experiment`` under its name (which must be new)."""
    if not isinstance(experiment, Experiment) or not experiment.name:
        raise ValueError(f"register: {experiment!r} is not a named Experiment")
    if experiment.name in _registered or experiment.name in _sources():
        raise ValueError(f"register: an experiment named {experiment.name!r} exists already")
    _registered[experiment.name] = experiment
    return experiment


def unregister(name: str) -> None:
    _registered.pop(name, None)


def get(name: str) -> Experiment:
    """The experiment called ``name`` (imported on first use)."""
    if name in _registered or name in _loaded:
        return _registered.get(name) or _loaded[name]
    source = _sources().get(name)
    if source is None:
        raise UnknownExperiment(f"unknown experiment {name!r}; valid: {', '.join(names())}")
    module, _, attribute = source.partition(":")
    experiment = getattr(importlib.import_module(module), attribute)
    if not isinstance(experiment, Experiment) or experiment.name != name:
        raise UnknownExperiment(f"{source} is not the Experiment {name!r}")
    _loaded[name] = experiment
    return experiment
