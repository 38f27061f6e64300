"""Shared fixtures: each scene's station, held at home, is built once per test
session (an iCub station takes about a second to build)."""

import functools

import pytest

from drake_curio.scenes.viewing import hold_home


@functools.lru_cache(maxsize=None)
def _held(scene: str):
    return hold_home(scene)


@pytest.fixture
def held_of():
    """``held_of(scene)``: the scene's HomeHold (station + constant home desired state)."""
    return _held
