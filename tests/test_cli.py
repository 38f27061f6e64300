import pytest

from drake_curio.cli import main


def test_scenes_lists_every_scene(capsys):
    assert main(["scenes"]) == 0
    out = capsys.readouterr().out
    for scene in ["poppy-tablet", "icub-table", "icub-cup", "icub-toys"]:
        assert scene in out


@pytest.mark.parametrize(
    "argv, message",
    [
        (["view", "mars"], "unknown scene 'mars'; valid scenes: icub-cup, icub-table, icub-toys, poppy-tablet"),
        (["snapshot", "mars", "--camera", "x", "--out", "x.png"], "unknown scene 'mars'"),
        (["snapshot", "poppy-tablet", "--camera", "eye", "--out", "x.png"], "valid cameras: tablet_camera"),
    ],
)
def test_bad_names_exit_2_with_one_line(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not (tmp_path / "x.png").exists()


def test_bad_number_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["view", "poppy-tablet", "--seconds", "-1"])
    assert exit_.value.code == 2


def test_snapshot_command_writes_files(tmp_path, capsys):
    out = tmp_path / "shot.png"
    assert main(["snapshot", "icub-cup", "--camera", "overhead", "--out", str(out)]) == 0
    assert out.exists() and (tmp_path / "shot_depth.png").exists()
