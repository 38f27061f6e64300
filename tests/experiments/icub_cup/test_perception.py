"""The perception demo's run directory (drake-curio run icub-cup --policy random-walk)."""

import json

import pytest

from drake_curio.cli import main
from drake_curio.experiments.icub_cup.perception import STEPS_FILE


def test_a_short_random_walk_writes_its_steps_summary_and_figures(tmp_path, capsys):
    out = tmp_path / "walk"
    code = main(["run", "icub-cup", "--policy", "random-walk", "--steps", "8", "--block", "1", "--out", str(out),
                 "--html"])
    assert code == 0
    lines = (out / STEPS_FILE).read_text().splitlines()
    records = [json.loads(line) for line in lines]
    assert [r["step"] for r in records] == list(range(1, 9))
    import re

    shown = json.loads(re.search(r"const events=(\[.*?\]);", (out / "replay.html").read_text()).group(1))
    assert [text.split(":")[0] for _, text in shown] == [f"step {k} of the random walk" for k in range(1, 9)]
    assert all(r["action"] in text for (_, text), r in zip(shown, records))
    assert {"action", "node", "tilt", "y", "xi", "abstraction"} <= set(records[0])
    summary = json.loads((out / "summary.json").read_text())
    assert summary["steps"] == 8 and summary["topples"] >= 0
    for name in ("fig8a_input_stream.png", "fig8bc_feature_and_error.png", "fig9a_cluster_centres.png"):
        assert (out / name).stat().st_size > 1000
    assert "8 steps in" in capsys.readouterr().out
    # The same directory again: refused in one line, nothing overwritten.
    assert main(["run", "icub-cup", "--policy", "random-walk", "--steps", "8", "--out", str(out)]) == 2
    assert "already holds a run" in capsys.readouterr().err
    assert (out / STEPS_FILE).read_text().splitlines() == lines


@pytest.mark.parametrize("argv, message", [
    (["--policy", "random"], "unknown policy 'random'; valid: random-walk"),
    (["--algorithm", "saggriac"], "unknown algorithm"),
])
def test_the_icub_cup_run_refuses_what_it_does_not_offer(tmp_path, capsys, argv, message):
    assert main(["run", "icub-cup", *argv, "--steps", "2", "--out", str(tmp_path / "x")]) == 2
    assert message in capsys.readouterr().err
