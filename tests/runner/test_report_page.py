"""The report as a person opens it: one page for one run, several runs and a
comparison, its words (captions, parameters, honest spreads) and every
image and link it references."""

import json

import pytest

from drake_curio.cli import main
from tests.pages import read_page


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Two sgim-actscl runs with a changed learner parameter and one random run (poppy-tablet, kinematic)."""
    root = tmp_path_factory.mktemp("runs")
    config = root / "learner.json"
    config.write_text(json.dumps({"learner": {"executions_per_goal": 3}}))
    for algorithm, seed, extra in (("sgim-actscl", 0, ["--config", str(config)]),
                                   ("sgim-actscl", 1, ["--config", str(config)]), ("random", 0, [])):
        assert main(["run", "poppy-tablet", "--algorithm", algorithm, "--episodes", "40", "--eval-every", "20",
                     "--seed", str(seed), "--out", str(root / f"{algorithm}-s{seed}"), *extra]) == 0
    (root / "random-s0" / "replay-1-2.html").write_text("<!doctype html>")  # a replay beside the run: linked
    return root


def report(dirs, out):
    assert main(["report", *map(str, dirs), "--out", str(out)]) == 0
    return read_page(out / "report.html")


def test_one_runs_report_has_captions_its_parameters_and_no_spread_or_test(runs, tmp_path):
    page = report([runs / "sgim-actscl-s0"], tmp_path / "one")
    assert "sgim-actscl: 1 run, seed 0" in page.text and "40 executions, evaluated every 20" in page.text
    assert "learner.executions_per_goal = 3" in page.text  # the parameter that differs from the defaults
    assert "±" not in page.text and "Welch" not in page.text
    assert len(page.captions) == len(page.images) == len(list((tmp_path / "one").glob("*.png")))
    assert all(len(caption) > 60 for caption in page.captions)
    assert any("seed 001 Fig. 5" in caption for caption in page.captions)
    assert any("seed 001 Fig. 6" in caption for caption in page.captions)  # the experiment's own figure
    assert [link.name for link in page.links] == ["sgim-actscl-s0"]


def test_several_runs_report_spreads_where_there_are_runs_and_links_each_and_its_replays(runs, tmp_path):
    page = report([runs / "sgim-actscl-s0", runs / "sgim-actscl-s1", runs / "random-s0"], tmp_path / "several")
    assert "sgim-actscl: 2 runs, seeds 0, 1" in page.text and "random: 1 run, seed 0" in page.text
    assert "±" in page.text and "Welch" not in page.text  # only one algorithm has two runs
    assert "nothing" not in page.text.split("Changed from the defaults")[1][:12]
    assert sorted(link.name for link in page.links) == ["random-s0", "replay-1-2.html", "sgim-actscl-s0",
                                                          "sgim-actscl-s1"]


def test_a_comparisons_report_tests_the_algorithms_against_the_lowest(tmp_path):
    out = tmp_path / "grid"
    assert main(["compare", "poppy-tablet", "--algorithms", "random,imitation", "--seeds", "2", "--episodes", "20",
                 "--eval-every", "10", "--jobs", "2", "--out", str(out)]) == 0
    page = read_page(out / "report" / "report.html")
    assert "Welch p vs" in page.text and "reference (lowest)" in page.text
    assert "imitation: 2 runs, seeds 0, 1" in page.text and "random: 2 runs, seeds 0, 1" in page.text
    assert len(page.links) == 4 and len(page.images) == len(page.captions) >= 5
