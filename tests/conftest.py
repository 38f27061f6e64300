"""Shared fixtures: each scene's station, held at home, is built once per test
session (an iCub station takes about a second to build); no test may make
Drake warn of a deprecation."""

import functools
import logging

import pytest

from drake_curio.scenes.viewing import hold_home


@functools.lru_cache(maxsize=None)
def _held(scene: str):
    return hold_home(scene)


@pytest.fixture
def held_of():
    """``held_of(scene)``: the scene's HomeHold (station + constant home desired state)."""
    return _held


class _Deprecations(logging.Handler):
    """Drake's C++ code logs through Python's ``drake`` logger; a deprecation
    it announces there (not a Python warning) is collected here."""

    def __init__(self):
        super().__init__(level=logging.WARNING)
        self.messages: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        if "deprecat" in record.getMessage().lower():
            self.messages.append(record.getMessage())


@pytest.fixture(autouse=True)
def no_drake_deprecations():
    """Fails a test during which Drake's C++ side logged a deprecation; Python
    deprecation warnings from pydrake are errors (pyproject.toml)."""
    handler = _Deprecations()
    logger = logging.getLogger("drake")
    logger.addHandler(handler)
    try:
        yield
    finally:
        logger.removeHandler(handler)
    assert not handler.messages, f"Drake logged a deprecation: {handler.messages[0]}"
