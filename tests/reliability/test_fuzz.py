"""Hypothesis fuzz of what a user types: configuration values (a --config
file, a run's config.json) and the command's options.  Whatever comes, the
answer is a configuration whose every number is finite and which reads back
as itself, or one refusal line; the command exits 0 or 2 and never raises.
FUZZ_EXAMPLES sets the examples per test (CI: 60)."""

import contextlib
import dataclasses as dc
import io
import math
import os
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from drake_curio import experiments
from drake_curio.cli import main
from drake_curio.runner.config import ConfigError, from_mapping

FUZZ = settings(max_examples=int(os.environ.get("FUZZ_EXAMPLES", "60")), deadline=None,
                suppress_health_check=[HealthCheck.too_slow], derandomize=True)

NUMBERS = st.one_of(st.integers(), st.integers(min_value=-10**40, max_value=10**40), st.floats(),
                    st.sampled_from([0, -1, 1, 2**63, -2**63 - 1, 1e-320, 1e308, float("inf"), float("nan")]))
JSON = st.recursive(st.one_of(st.none(), st.booleans(), NUMBERS, st.text(max_size=8)),
                    lambda inner: st.one_of(st.lists(inner, max_size=4),
                                            st.dictionaries(st.text(max_size=6), inner, max_size=4)),
                    max_leaves=12)
CONFIG_TYPES = [(name, section, cls) for name in ("poppy-tablet", "planar-arm", "icub-cup", "playroom-toy")
                for section, cls in (("world", experiments.get(name).config_type),
                                     ("learner", experiments.get(name).learner_config_type))]


def numbers_in(value):
    if dc.is_dataclass(value):
        value = dc.asdict(value)
    if isinstance(value, dict):
        value = list(value.values())
    if isinstance(value, (list, tuple)):
        for item in value:
            yield from numbers_in(item)
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        yield value


@pytest.mark.parametrize("name, section, cls", CONFIG_TYPES, ids=[f"{n}-{s}" for n, s, _ in CONFIG_TYPES])
@FUZZ
@given(data=st.data())
def test_any_configuration_values_give_a_sane_configuration_or_one_refusal(name, section, cls, data):
    fields = [f.name for f in dc.fields(cls)]
    keys = data.draw(st.lists(st.one_of(st.sampled_from(fields), st.text(max_size=6)), max_size=4, unique=True))
    defaults = dc.asdict(cls())
    mapping = {key: data.draw(st.one_of(JSON, st.just(defaults.get(key)))) for key in keys}
    try:
        config = from_mapping(cls, mapping, section)
    except ConfigError as error:
        assert "\n" not in str(error) and len(str(error)) < 600
        return
    assert all(math.isfinite(v) and abs(v) < 2**63 for v in numbers_in(config))
    assert from_mapping(cls, dc.asdict(config), section) == config  # config.json reads back as the run


TOKENS = st.one_of(st.sampled_from(["", " ", "0", "1", "-1", "2", "3", "1e400", "inf", "nan", "-0", "9" * 40,
                                    "true", "no", "x", "--", "random", "saggriac", "kinematic", "dynamic",
                                    "1.5", "1e-9", "\x01", "2147483648", "0\n", "1\n2", " 3 ", "a\nb"]),
                   st.text(max_size=5))
RUN_OPTIONS = ["--algorithm", "--policy", "--mode", "--seed", "--eval-every", "--checkpoint-every", "--config",
               "--noise", "--settle"]
FLAGS = ["--resume", "--html"]


def call(argv) -> tuple[int, str]:
    err = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exit:  # argparse's refusals
            code = exit.code
    return code, err.getvalue()


def assert_answered(code, err):
    assert code in (0, 2), (code, err)
    if code == 2:
        assert err.count("\n") == 1 and err.startswith(("drake-curio: ", "drake-curio run: ", "drake-curio compare: "))
        assert "Traceback" not in err


@FUZZ
@given(options=st.lists(st.tuples(st.sampled_from(RUN_OPTIONS), TOKENS), max_size=4),
       flags=st.lists(st.sampled_from(FLAGS), max_size=2, unique=True))
def test_any_run_options_run_or_are_refused_in_one_line(options, flags):
    with tempfile.TemporaryDirectory() as scratch:
        argv = ["run", "planar-arm", "--episodes", "2", "--out", str(Path(scratch) / "run")]
        argv += [item for pair in options for item in pair] + flags
        assert_answered(*call(argv))


COMPARE_OPTIONS = ["--algorithms", "--seeds", "--jobs", "--mode", "--eval-every", "--executor", "--scheduler",
                   "--episodes", "--noise", "--config"]


@FUZZ
@given(options=st.lists(st.tuples(st.sampled_from(COMPARE_OPTIONS), TOKENS), max_size=4))
def test_any_compare_plan_options_plan_or_are_refused_in_one_line(options):
    with tempfile.TemporaryDirectory() as scratch:
        argv = ["compare", "planar-arm", "--plan", "--out", str(Path(scratch) / "grid")]
        argv += [item for pair in options for item in pair]
        if "--episodes" not in argv:
            argv += ["--episodes", "3"]
        code, err = call(argv)
        assert_answered(code, err)
        if code == 2 and "--jobs" not in argv and "--executor" not in argv and "--scheduler" not in argv:
            assert not (Path(scratch) / "grid" / "jobs.json").exists()  # a refused plan writes none
