"""The ObjectRecognizer system alone, fed rendered overhead views of the
icub-toys scene with FixValue (seed 000 Sec. IV-B)."""

import numpy as np
import pytest

from drake_curio.experiments.icub_toys.views import AREA_IN_IMAGE, TOYS, ToyViews
from drake_curio.learning.recognition import RecognizerConfig
from drake_curio.systems.object_recognizer import RECOGNITION, ObjectRecognizer

CONFIG = RecognizerConfig(area=AREA_IN_IMAGE)


@pytest.fixture(scope="module")
def views():
    return ToyViews()


def _look(system, context, views, toy, label, rng):
    views.random_view(toy, rng)
    for port in ("color_image", "depth_image"):
        image = views.station.diagram.GetOutputPort(f"overhead.{port}").Eval(views.context)
        system.GetInputPort(port).FixValue(context, image)
    system.GetInputPort("label").FixValue(context, [TOYS.index(label) if label else -1])
    system.ExecuteForcedEvents(context)
    return dict(zip(RECOGNITION, system.GetOutputPort("recognition").Eval(context)))


def test_rendered_views_are_learnt_then_recognised(views):
    """Three labelled views of each toy, then held-out views of the easy
    toys (dog, ball) without a label: recognised, and nothing learnt from
    them; the competence of a labelled view of a known toy is above c1."""
    system = ObjectRecognizer(TOYS, CONFIG)
    context = system.CreateDefaultContext()
    rng = np.random.default_rng(0)
    first = _look(system, context, views, "dog", "dog", rng)
    assert first["seen"] == 1 and first["b_m1"] == -1 and first["gamma"] == -1.0  # nothing known yet
    for _ in range(3):
        for toy in TOYS:
            _look(system, context, views, toy, toy, rng)
    known = len(system.recognizer(context).views)
    for toy in ("dog", "ball"):
        for _ in range(3):
            seen = _look(system, context, views, toy, None, rng)
            assert TOYS[int(seen["b_m1"])] == toy and seen["p_m1"] > seen["p_m2"] >= 0
    assert len(system.recognizer(context).views) == known
    labelled = _look(system, context, views, "ball", "ball", rng)
    assert labelled["gamma"] > -1.0 and labelled["n_m1"] >= 1


def test_an_empty_table_is_no_view_and_a_bad_label_is_refused(views):
    system = ObjectRecognizer(TOYS, CONFIG)
    context = system.CreateDefaultContext()
    views.place("dog", 0.95, -0.4, 0.0)  # parked: out of view
    for port in ("color_image", "depth_image"):
        system.GetInputPort(port).FixValue(context, views.station.diagram.GetOutputPort(f"overhead.{port}").Eval(
            views.context))
    system.GetInputPort("label").FixValue(context, [0])
    system.ExecuteForcedEvents(context)
    assert system.GetOutputPort("recognition").Eval(context)[-1] == 0.0
    system.GetInputPort("label").FixValue(context, [7])
    with pytest.raises(ValueError, match="label 7"):
        system.ExecuteForcedEvents(context)
