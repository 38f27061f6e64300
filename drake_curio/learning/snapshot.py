"""A learner's whole state as JSON values and numpy arrays, for checkpoints
that never unpickle (:mod:`drake_curio.runner.checkpoint`).

:func:`snapshot` walks an object graph and returns ``(values, arrays)``:
JSON for the structure and the scalars, one array per ndarray.
:func:`rebuild` makes the graph again.  What it knows:

* None, bool, int, str, float (non-finite ones too), numpy scalars;
* lists, tuples, dicts (any keys it knows), ndarrays (dtype kept);
* numpy Generators (their bit generator's state);
* instances of classes defined at the top level of a ``drake_curio.learning``
  module (dataclasses included), attribute by attribute; such an object
  reached twice is stored once and rebuilt as one object (a reuse option
  and the target option it shares).  Arrays and containers reached twice
  come back as copies (no learner here shares one).

Anything else (a lambda, an open file, a class from elsewhere, a subclass
of int, tuple, list or dict such as a namedtuple) is a TypeError naming
where it was found, so a learner that grows such an attribute fails its
checkpoint test instead of writing a checkpoint that cannot be read.
:func:`rebuild` creates only such classes (the class's own module must be
the one named) and numpy's bit generators, and never runs an
``__init__``; values it cannot read are a ValueError.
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
        if value is None or type(value) in (bool, int, str):
            return value
        if type(value) is float:
            return value if math.isfinite(value) else {"float": repr(value)}
        if isinstance(value, np.ndarray):
            if value.dtype == object:
                raise TypeError(f"snapshot: {where} is an object array")
            key = f"a{len(arrays)}"
            arrays[key] = value
            return {"array": key}
        if type(value) is list:
            return [encode(v, f"{where}[{i}]") for i, v in enumerate(value)]
        if type(value) is tuple:
            return {"tuple": [encode(v, f"{where}[{i}]") for i, v in enumerate(value)]}
        if type(value) is dict:
            return {"dict": [[encode(k, f"{where} key"), encode(v, f"{where}[{k!r}]")] for k, v in value.items()]}
        if type(value) is np.random.Generator:
            if value.bit_generator.state["bit_generator"] not in BIT_GENERATORS:
                raise TypeError(f"snapshot: {where} draws from a {value.bit_generator.state['bit_generator']}")
            return {"generator": value.bit_generator.state}
        cls = type(value)
        if not _ours(cls) or not hasattr(value, "__dict__"):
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
    try:
        return _rebuild(values, arrays)
    except ValueError:
        raise
    except (KeyError, TypeError, AttributeError, IndexError, ImportError, RecursionError) as error:
        raise ValueError(f"snapshot: cannot be rebuilt ({type(error).__name__}: {error})") from None


BIT_GENERATORS = ("PCG64", "PCG64DXSM", "MT19937", "Philox", "SFC64")


def _ours(cls) -> bool:
    """A class defined at the top level of a module of the package."""
    module = cls.__module__
    return (module == PACKAGE or module.startswith(PACKAGE + ".")) and "." not in cls.__qualname__


def _rebuild(values: dict, arrays) -> object:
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
            if state.get("bit_generator") not in BIT_GENERATORS:
                raise ValueError(f"snapshot: unknown bit generator {state.get('bit_generator')!r}")
            generator = np.random.Generator(getattr(np.random, state["bit_generator"])())
            generator.bit_generator.state = state
            return generator
        if "ref" in value:
            return made[value["ref"]]
        if "object" in value:
            module, _, name = value["object"].partition(":")
            if not (module == PACKAGE or module.startswith(PACKAGE + ".")) or not name.isidentifier():
                raise ValueError(f"snapshot: class {value['object']} is outside {PACKAGE}")
            cls = getattr(importlib.import_module(module), name, None)
            if not isinstance(cls, type) or cls.__module__ != module or not _ours(cls):
                raise ValueError(f"snapshot: {value['object']} is not a class defined in {module}")
            instance = object.__new__(cls)
            made[value["id"]] = instance
            instance.__dict__.update({k: decode(v) for k, v in value["attributes"].items()})
            return instance
        raise ValueError(f"snapshot: cannot read {value!r}")

    return decode(values["root"])


def _hashable(key):
    return tuple(_hashable(k) for k in key) if isinstance(key, list) else key
