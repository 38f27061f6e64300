"""``drake-curio gallery``: one page over the experiments that reproduce the
sources: each scene's picture, a replay, the headline figure, the commands."""

import json
import re

from drake_curio.cli import main
from tests.pages import read_page


def test_the_gallery_shows_each_experiments_scene_replay_headline_and_commands(tmp_path, capsys):
    out = tmp_path / "gallery"
    assert main(["gallery", "--out", str(out), "--only", "playroom-toy,poppy-tablet"]) == 0
    page = read_page(out / "index.html")
    assert page.text.index("seed 001: SGIM-ACTSCL") < page.text.index("seed 004: IAC")  # the sources' order
    assert "drake-curio compare poppy-tablet --mode dynamic" in page.text
    assert "drake-curio compare playroom-toy" in page.text
    assert len(page.images) == 4 and len(page.captions) == 2  # two scenes, two headline figures
    assert all(len(image) > 5_000 for image in page.images)  # rendered, not blank
    replays = {link.relative_to(out).as_posix() for link in page.links if link.suffix == ".html"}
    assert replays == {"poppy-tablet/sgim-actscl-run/replay-0-3.html", "playroom-toy/iac-run/replay-0-29.html"}
    shown = json.loads(re.search(r"const events=(\[.*?\]);", (out / "poppy-tablet" / "sgim-actscl-run" /
                                                               "replay-0-3.html").read_text()).group(1))
    assert len(shown) == 4 and all("strategy" in text and "task space omega" in text for _, text in shown)
    assert {link.name for link in page.links if link.suffix == ".md"} == {"poppy-tablet.md", "playroom.md"}
    assert main(["gallery", "--out", str(out), "--only", "poppy-tablet"]) == 0  # built again over the old one


def test_the_gallery_refuses_an_experiment_it_does_not_show(tmp_path, capsys):
    assert main(["gallery", "--out", str(tmp_path / "g"), "--only", "planar-arm"]) == 2
    err = capsys.readouterr().err
    assert "--only planar-arm: not in the gallery" in err and "poppy-tablet" in err
    assert not (tmp_path / "g").exists()
