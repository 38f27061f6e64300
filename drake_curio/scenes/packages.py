"""Where the project's models live and how Drake's parser finds them.

``package://drake_curio/...`` is the ``models/`` folder of this repository (or
of the installed package), and ``package://iCub/...`` is the converted copy of
the ``icub-models`` package made by :mod:`drake_curio.scenes.icub_assets`.
"""

from __future__ import annotations

from pathlib import Path

from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import MultibodyPlant

from drake_curio.scenes.icub_assets import ICUB_MODEL, prepare_icub

_PACKAGE_DIR = Path(__file__).resolve().parents[1]


def models_dir() -> Path:
    """The folder behind ``package://drake_curio``.

    In a source checkout (editable install) this is ``<repo>/models``; a wheel
    installs the same files as ``drake_curio/_models``.
    """
    for candidate in (_PACKAGE_DIR / "_models", _PACKAGE_DIR.parent / "models"):
        if (candidate / "package.xml").exists():
            return candidate
    raise FileNotFoundError("drake_curio models folder not found (expected models/package.xml)")


def make_parser(plant: MultibodyPlant, icub_model: str | None = ICUB_MODEL) -> Parser:
    """A Parser that resolves ``package://drake_curio`` and, if asked, ``package://iCub``."""
    parser = Parser(plant)
    parser.package_map().Add("drake_curio", str(models_dir()))
    if icub_model:
        parser.package_map().Add("iCub", str(prepare_icub(icub_model)))
    return parser
