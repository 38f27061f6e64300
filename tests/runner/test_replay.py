"""``drake-curio replay``: chosen executions of a finished run, executed
again from the log, checked against it, on one page framed on the robot and
labelled with each decision."""

import base64
import json
import re
import struct

import pytest

from drake_curio.cli import main
from drake_curio.scenes.scenario import load_scenario


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("replay") / "run"
    assert main(["run", "poppy-tablet", "--algorithm", "sgim-actscl", "--episodes", "30", "--eval-every", "10",
                 "--out", str(out)]) == 0
    return out


def labels(page: str) -> list[list]:
    """The overlay's (start time, text) pairs."""
    return json.loads(re.search(r"const events=(\[.*?\]);", page).group(1))


def commands(page: str) -> list[bytes]:
    """The Meshcat commands a StaticHtml page embeds (msgpack, base64)."""
    return [base64.b64decode(m) for m in re.findall(r'base64,([A-Za-z0-9+/=]+)"\)', page)]


def test_a_replay_of_chosen_executions_is_framed_on_the_robot_and_labels_each(run, capsys):
    assert main(["replay", str(run), "--episodes", "20..23"]) == 0
    assert "each within 1e-05 of its log line" in capsys.readouterr().out
    page = (run / "replay-20-23.html").read_text()
    records = [json.loads(line) for line in (run / "episodes.jsonl").read_text().splitlines()]
    shown = labels(page)
    assert [text.split(" ")[1] for _, text in shown] == ["20", "21", "22", "23"]
    assert [t for t, _ in shown] == sorted(t for t, _ in shown) and shown[0][0] == 0.0
    for (_, text), record in zip(shown, records[20:24]):
        assert f"strategy {record['strategy']}" in text and f"task space {record['task_space']}" in text
    target = load_scenario("poppy-tablet").view.target  # Meshcat's y-up frame: (x, z, -y)
    (camera,) = [c for c in commands(page) if b"set_target" in c]
    assert struct.pack(">d", target[0]) in camera and struct.pack(">d", target[2]) in camera


def test_a_log_line_that_does_not_execute_again_writes_no_replay(run, tmp_path, capsys):
    import shutil

    copy = tmp_path / "run"
    shutil.copytree(run, copy)
    lines = (copy / "episodes.jsonl").read_text().splitlines()
    record = json.loads(lines[3])
    record["outcome"]["touched"] = not record["outcome"]["touched"]  # the logged outcome is not this policy's
    lines[3] = json.dumps(record)
    (copy / "episodes.jsonl").write_text("\n".join(lines) + "\n")
    assert main(["replay", str(copy), "--episodes", "5..6"]) == 2  # line 4 comes before: executed and checked
    assert "line 4: executed again, its outcome" in capsys.readouterr().err
    assert not (copy / "replay-5-6.html").exists()


@pytest.mark.parametrize("episodes, message", [
    ("7..5", "5 comes before 7"), ("0..30", "logs executions 0..29"), ("three", "give K..M"),
    ("0..400", "at most 100 executions"),
])
def test_a_range_the_run_does_not_have_is_refused_in_one_line(run, episodes, message, capsys):
    assert main(["replay", str(run), "--episodes", episodes]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_a_replay_is_not_written_over_nor_asked_of_an_experiment_without_one(run, tmp_path, capsys):
    assert main(["replay", str(run), "--episodes", "2", "--out", str(tmp_path / "two.html")]) == 0
    assert len(labels((tmp_path / "two.html").read_text())) == 1
    assert main(["replay", str(run), "--episodes", "2", "--out", str(tmp_path / "two.html")]) == 2
    assert "exists already" in capsys.readouterr().err
    assert main(["replay", str(tmp_path), "--episodes", "0"]) == 2
    assert "holds no run (no config.json)" in capsys.readouterr().err
    random = tmp_path / "random"
    assert main(["run", "planar-arm", "--policy", "random", "--episodes", "2", "--out", str(random)]) == 0
    capsys.readouterr()
    assert main(["replay", str(random), "--episodes", "0"]) == 2
    assert "is a run of --policy (no config.json)" in capsys.readouterr().err
    long_arm = tmp_path / "arm"  # the planar-arm scene's arm has three joints
    assert main(["run", "planar-arm", "--algorithm", "random", "--episodes", "3", "--joints", "7",
                 "--out", str(long_arm)]) == 0
    capsys.readouterr()
    assert main(["replay", str(long_arm), "--episodes", "0..1"]) == 2
    assert "planar-arm has no replay of its executions" in capsys.readouterr().err


def test_a_stepwise_runs_steps_act_again_on_the_world_as_it_went_on(tmp_path, capsys):
    room = tmp_path / "room"
    assert main(["run", "playroom-toy", "--steps", "12", "--mode", "kinematic", "--out", str(room)]) == 0
    assert main(["replay", str(room), "--episodes", "8..11"]) == 0
    page = (room / "replay-8-11.html").read_text()
    records = [json.loads(line) for line in (room / "episodes.jsonl").read_text().splitlines()]
    shown = labels(page)
    assert [text.split(" ")[1] for _, text in shown] == ["8", "9", "10", "11"]
    assert [t for t, _ in shown] == [0.0, 1.0, 2.0, 3.0]  # one period a step, no pause between steps
    assert all(f"behaviour {r['behaviour']}" in text for (_, text), r in zip(shown, records[8:]))
    lines = (room / "episodes.jsonl").read_text().splitlines()
    tampered = json.loads(lines[5])
    tampered["robot"][0] += 0.01  # a step before the page's: the world went elsewhere
    lines[5] = json.dumps(tampered)
    (room / "episodes.jsonl").write_text("\n".join(lines) + "\n")
    assert main(["replay", str(room), "--episodes", "8..11", "--out", str(tmp_path / "again.html")]) == 2
    assert "line 6: executed again, its robot[0] differs" in capsys.readouterr().err
    assert not (tmp_path / "again.html").exists()
