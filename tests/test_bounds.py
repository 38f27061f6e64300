"""The declarative bounds of configuration fields (drake_curio/bounds.py)."""

import dataclasses as dc
import math
import re

import pytest

from drake_curio import experiments
from drake_curio.bounds import Bounds, bounded, bounds_of, check


@dc.dataclass(frozen=True)
class Arm:
    noise: float = bounded(0.02, ge=0, le=1, unit="world units")
    settle: float = bounded(1.5, gt=0, le=60)
    width: float = bounded(0.02, ge=0, lt=0.5)
    joints: int = bounded(3, ge=2, integer=True)
    mode: str = bounded("kinematic", choices=("kinematic", "dynamic"))
    free: float = 1.0

    def __post_init__(self):
        check(self)


@dc.dataclass(frozen=True)
class QuietArm(Arm):
    noise: float = 0.0  # another default: the bounds stay the base's


@pytest.mark.parametrize("field, good, bad, message", [
    ("noise", 1.0, 1.01, "Arm.noise=1.01; must be in [0, 1] (world units)"),
    ("noise", 0.0, -0.01, "Arm.noise=-0.01; must be in [0, 1] (world units)"),
    ("noise", 0.5, math.nan, "Arm.noise=nan; must be in [0, 1] (world units)"),
    ("settle", 60.0, 0.0, "Arm.settle=0.0; must be in (0, 60]"),
    ("width", 0.0, 0.5, "Arm.width=0.5; must be in [0, 0.5)"),
    ("joints", 2, 1, "Arm.joints=1; must be an integer >= 2"),
    ("joints", 2, 2.0, "Arm.joints=2.0; must be an integer >= 2"),
    ("mode", "dynamic", "fast", "Arm.mode='fast'; allowed: kinematic, dynamic"),
])
def test_a_value_outside_its_bounds_is_one_line_naming_the_field_and_what_is_allowed(field, good, bad, message):
    Arm(**{field: good})
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$") as error:
        Arm(**{field: bad})
    assert "\n" not in str(error.value)


def test_a_subclass_that_changes_a_default_keeps_the_bounds():
    assert QuietArm().noise == 0.0
    with pytest.raises(ValueError, match=r"QuietArm\.noise=2\.0; must be in \[0, 1\]"):
        QuietArm(noise=2.0)
    assert bounds_of(QuietArm, "free") is None and Arm(free=-1e9).free == -1e9  # no bounds: anything


def test_a_default_outside_its_own_bounds_is_refused_where_it_is_declared():
    with pytest.raises(ValueError, match=r"the default 2 is outside its own bounds \(must be in \[0, 1\]\)"):
        bounded(2, ge=0, le=1)


def test_one_sided_bounds_read_as_inequalities():
    assert Bounds(ge=1).words() == "must be >= 1" and Bounds(gt=0).words() == "must be > 0"
    assert Bounds(le=3).words() == "must be <= 3" and Bounds(lt=3, integer=True).words() == "must be an integer < 3"


def test_every_scalar_parameter_of_every_experiment_declares_its_bounds():
    """The one way to bound a value is used by every world and learner
    configuration (the algorithm is checked against its family's presets, the opening strategy against
    the preset's strategies)."""
    missing = []
    for name in experiments.names():
        experiment = experiments.get(name)
        for cls in (experiment.config_type, experiment.learner_config_type):
            for field in dc.fields(cls):
                value = getattr(cls(), field.name)
                if (isinstance(value, (int, float, str)) and not isinstance(value, bool)
                        and field.name not in ("algorithm", "opening") and bounds_of(cls, field.name) is None):
                    missing.append(f"{cls.__name__}.{field.name}")
    assert missing == []
