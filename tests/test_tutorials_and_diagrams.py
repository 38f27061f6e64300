"""Tutorials and diagram scripts run as they are, so they never rot."""

import runpy
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


WRITES = {
    "01_load_look_picture.py": ("poppy-tablet.html", "poppy-tablet_tablet_camera.png"),
    "02_curious_poppy.py": ("curious_poppy.html",),
    "03_bring_your_own_world.py": ("two-link/report/report.html", "two-link/saggriac/checkpoint.npz"),
    "04_unit_test_a_system.py": (),
    "05_slow_features_from_pixels.py": (),
    "06_curious_playroom.py": ("playroom.html",),
}


@pytest.mark.parametrize("path", sorted((ROOT / "tutorials").glob("*.py")), ids=lambda p: p.name)
def test_tutorial_runs(path, tmp_path, monkeypatch):
    from drake_curio import experiments

    monkeypatch.setenv("DRAKE_CURIO_OUT", str(tmp_path))
    try:
        runpy.run_path(str(path), run_name="__main__")
    finally:
        experiments.unregister("two-link")  # tutorial 03 registers its own experiment
    for name in WRITES[path.name]:
        assert (tmp_path / name).stat().st_size > 10_000


@pytest.mark.parametrize(
    "path", sorted(p for p in (ROOT / "diagrams").glob("*.py") if not p.name.startswith("_")), ids=lambda p: p.name
)
def test_diagram_script_writes_graphviz(path, tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(ROOT / "diagrams"))
    monkeypatch.setattr(sys, "argv", [str(path), "--out", str(tmp_path)])
    runpy.run_path(str(path), run_name="__main__")
    written = list(tmp_path.glob("*.dot"))
    assert len(written) == 1
    text = written[0].read_text()
    assert text.startswith("digraph") and "plant" in text and "scene_graph" in text
    if path.name == "curious_poppy.py":
        assert "curiosity" in text and "dmp" in text and "tablet" in text
    if path.name == "icub_cup_world.py":
        assert all(name in text for name in ("roadmap", "experimenter", "eyes", "slow_features"))
    if path.name == "icub_cup_ccsa.py":
        assert all(name in text for name in ("roadmap", "experimenter", "eyes", "agent", "sensation"))
