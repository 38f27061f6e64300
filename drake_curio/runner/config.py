"""Run configurations: frozen dataclasses built from JSON mappings (a
``--config`` file, a run directory's config.json), checked at the boundary.

Every key must be a field of the dataclass and every value of the field's
type (as its default has it); the dataclass's own ``__post_init__`` checks
ranges.  Any mistake is a :class:`ConfigError` with one line naming the key.
"""

from __future__ import annotations

import dataclasses as dc
import math
from pathlib import Path

from drake_curio.files import parse_json


class ConfigError(ValueError):
    """A malformed configuration (one line naming the key and what is wrong)."""


def from_mapping(cls, mapping, where: str):
    """``cls(**mapping)`` with every key and value checked against ``cls``'s
    fields and defaults; ``where`` names the mapping in messages."""
    if not isinstance(mapping, dict):
        raise ConfigError(f"{where} must be a mapping of parameters, not {type(mapping).__name__}")
    defaults = cls()
    names = [f.name for f in dc.fields(cls)]
    for key in mapping:
        if key not in names:
            raise ConfigError(f"{where}: unknown parameter {key!r}; valid: {', '.join(names)}")
    values = {key: _like(getattr(defaults, key), value, f"{where}.{key}") for key, value in mapping.items()}
    try:
        return cls(**values)
    except (TypeError, ValueError) as error:
        raise ConfigError(f"{where}: {error}") from None


def _like(default, value, where: str):
    """``value`` converted to the type of ``default``."""
    if dc.is_dataclass(default) or (default is None and isinstance(value, dict)):
        if value is None:
            return None
        return from_mapping(type(default), value, where)
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ConfigError(f"{where} must be true or false, not {_short(value)}")
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where} must be an integer, not {_short(value)}")
        if abs(value) > MAX_INTEGER:
            raise ConfigError(f"{where} must be at most {MAX_INTEGER} in size, not {_short(value)}")
        return value
    if isinstance(default, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{where} must be a number, not {_short(value)}")
        if isinstance(value, int) and abs(value) > MAX_INTEGER or not math.isfinite(value):
            raise ConfigError(f"{where} must be a finite number, not {_short(value)}")
        return float(value)
    if isinstance(default, str):
        if not isinstance(value, str):
            raise ConfigError(f"{where} must be a string, not {_short(value)}")
        return value
    if isinstance(default, tuple):
        if isinstance(value, dict) and default and isinstance(default[0], tuple):
            value = list(value.items())  # {"name": x} for a tuple of (name, x) pairs
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{where} must be a list, not {_short(value)}")
        if default and isinstance(default[0], tuple):
            return tuple(tuple(_like(d, v, where) for d, v in zip(default[0], _pair(item, where))) for item in value)
        return tuple(_like(default[0] if default else value_item, value_item, where) for value_item in value)
    return value


MAX_INTEGER = 2**63 - 1
"""No parameter is a number beyond a 64-bit integer, and none is infinite or
NaN: such values overflow, allocate without end, or make every comparison
false (each configuration's own ranges come after)."""


def _short(value) -> str:
    """A value for a one-line message: at most 60 characters of its repr."""
    text = repr(value) if not isinstance(value, int) or abs(value) < 10**50 else f"an integer of {len(str(abs(value)))} digits"
    return text if len(text) <= 60 else text[:57] + "..."


def _pair(item, where):
    if not isinstance(item, (list, tuple)) or len(item) != 2:
        raise ConfigError(f"{where}: every entry must be a [name, value] pair, not {_short(item)}")
    return item


def read_json(path: Path, what: str) -> dict:
    """A JSON object from ``path``; a ConfigError if it is not one."""
    path = Path(path)
    try:
        value = parse_json(path.read_text(encoding="utf-8"))
    except OSError as error:
        raise ConfigError(f"cannot read {what} {path}: {error.strerror}") from None
    except ValueError as error:  # bad syntax or encoding, an integer of thousands of digits, deep nesting
        raise ConfigError(f"{what} {path} is not valid JSON ({error})") from None
    if not isinstance(value, dict):
        raise ConfigError(f"{what} {path} must hold a JSON object, not {type(value).__name__}")
    return value
