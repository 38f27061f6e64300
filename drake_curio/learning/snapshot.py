"""A learner's whole state as JSON values and numpy arrays, for checkpoints
that never unpickle (:mod:`drake_curio.runner.checkpoint`).

:func:`snapshot` walks an object graph and returns ``(values, arrays)``:
JSON for the structure and the scalars, one array per ndarray.
:func:`rebuild` makes the graph again.  What it knows:

* None, bool, int, str, float (non-finite ones too), numpy scalars;
* lists, tuples, dicts (any keys it knows), ndarrays (dtype kept);
* numpy Generators (their bit generator's state);
* instances of classes defined in ``drake_curio.learning`` (dataclasses
  included), attribute by attribute; an object reached twice is stored
  once and rebuilt as one object (a reuse option and the target option it
  shares).

Anything else (a lambda, an open file, a class from elsewhere) is a
TypeError naming where it was found, so a learner that grows such an
attribute fails its checkpoint test instead of writing a checkpoint that
cannot be read.  :func:`rebuild` creates only classes of
``drake_curio.learning`` and never runs their ``__init__``.
"""

from __future__ import annotations

import importlib
import math

import numpy as np

PACKAGE = "drake_curio.learning"


def snapshot(root) -> tuple[dict, dict[str, np.ndarray]]:
    """(values, arrays) of ``root`` (module docstring)."""
    arrays: dict[str, np.ndarray] = {}
    seen: dict[int, int] = {}
    keep = []  # the objects numbered in ``seen`` stay alive while it runs

    def encode(value, where):
        if isinstance(value, np.generic):
            return {"scalar": value.dtype.str, "value": encode(value.item(), where)}
        if value is None or isinstance(value, (bool, int, str)):
            return value
        if isinstance(value, float):
            return value if math.isfinite(value) else {"float": repr(value)}
        if isinstance(value, np.ndarray):
            if value.dtype == object:
                raise TypeError(f"snapshot: {where} is an object array")
            key = f"a{len(arrays)}"
            arrays[key] = value
            return {"array": key}
        if isinstance(value, list):
            return [encode(v, f"{where}[{i}]") for i, v in enumerate(value)]
        if isinstance(value, tuple):
            return {"tuple": [encode(v, f"{where}[{i}]") for i, v in enumerate(value)]}
        if isinstance(value, dict):
            return {"dict": [[encode(k, f"{where} key"), encode(v, f"{where}[{k!r}]")] for k, v in value.items()]}
        if isinstance(value, np.random.Generator):
            return {"generator": value.bit_generator.state}
        cls = type(value)
        if not cls.__module__.startswith(PACKAGE) or not hasattr(value, "__dict__"):
            raise TypeError(f"snapshot: {where} is a {cls.__module__}.{cls.__qualname__}, which a checkpoint cannot hold")
        if id(value) in seen:
            return {"ref": seen[id(value)]}
        seen[id(value)] = number = len(seen)
        keep.append(value)
        attributes = {name: encode(v, f"{where}.{name}") for name, v in vars(value).items()}
        return {"object": f"{cls.__module__}:{cls.__qualname__}", "id": number, "attributes": attributes}

    return {"root": encode(root, "root")}, arrays


def rebuild(values: dict, arrays) -> object:
    """The object graph :func:`snapshot` described; a ValueError when the
    values are not such a description or name a class outside the package."""
    made: dict[int, object] = {}

    def decode(value):
        if value is None or isinstance(value, (bool, int, float, str)):
            return value
        if isinstance(value, list):
            return [decode(v) for v in value]
        if not isinstance(value, dict) or len(value) == 0:
            raise ValueError(f"snapshot: cannot read {value!r}")
        if "float" in value:
            return float(value["float"])
        if "scalar" in value:
            return np.dtype(value["scalar"]).type(decode(value["value"]))
        if "array" in value:
            return np.array(arrays[value["array"]])
        if "tuple" in value:
            return tuple(decode(v) for v in value["tuple"])
        if "dict" in value:
            return {_hashable(decode(k)): decode(v) for k, v in value["dict"]}
        if "generator" in value:
            state = value["generator"]
            generator = np.random.Generator(getattr(np.random, state["bit_generator"])())
            generator.bit_generator.state = state
            return generator
        if "ref" in value:
            return made[value["ref"]]
        if "object" in value:
            module, _, name = value["object"].partition(":")
            if not module.startswith(PACKAGE + ".") and module != PACKAGE:
                raise ValueError(f"snapshot: class {value['object']} is outside {PACKAGE}")
            cls = importlib.import_module(module)
            for part in name.split("."):
                cls = getattr(cls, part)
            instance = object.__new__(cls)
            made[value["id"]] = instance
            instance.__dict__.update({k: decode(v) for k, v in value["attributes"].items()})
            return instance
        raise ValueError(f"snapshot: cannot read {value!r}")

    return decode(values["root"])


def _hashable(key):
    return tuple(_hashable(k) for k in key) if isinstance(key, list) else key
