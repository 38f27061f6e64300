"""What the icub-cup analysis reads from a log: the world's events and
what each frozen abstraction follows (drake_curio.experiments.icub_cup.analysis)."""

import numpy as np

from drake_curio.experiments.icub_cup.analysis import analysis, frozen_encodings, world_events

TAU = 20


def log(y_of, steps=2000, freeze_at=1600, seed=0):
    """A log of a hand walking over the columns, the cup down mostly while
    the hand is in the East half (so that cup down and the column are
    correlated, as the experimenter's clearance makes them), with an
    iteration every TAU steps whose y is ``y_of(column, down, rng)`` and a
    freeze at the iteration ending at step ``freeze_at``."""
    rng = np.random.default_rng(seed)
    column, records = 5, []
    for _ in range(steps):
        column = int(np.clip(column + rng.integers(-1, 2), 0, 9))
        down = column < 4 if rng.uniform() < 0.8 else column >= 4
        records.append({"action": "North", "node": [column, 2], "tilt": 1.5 if down else 0.0, "down": bool(down),
                        "grasped": False, "reward": 0.0, "misfa": None})
    for end in range(TAU - 1, steps, TAU):
        window = records[end - TAU + 1:end + 1]
        y = [y_of(r["node"][0], r["down"], rng) for r in window]
        records[end]["misfa"] = {"y": y, "frozen": end + 1 == freeze_at, "stream": 0}
    return records


def test_an_abstraction_that_follows_the_cup_is_told_from_one_that_follows_the_hand():
    cup = frozen_encodings(log(lambda column, down, rng: float(down) + 0.1 * rng.normal()))
    hand = frozen_encodings(log(lambda column, down, rng: column + 0.1 * rng.normal()))
    assert len(cup) == len(hand) == 1 and cup[0]["step"] == 1600 and cup[0]["samples"] == 1000
    assert cup[0]["r down"] > 0.95 and cup[0]["r down within nodes"] > 0.95
    # the hand's column is correlated with cup down overall, but not within a node: the test the page reports
    assert hand[0]["r column"] > 0.95 and hand[0]["r down"] > 0.4 and hand[0]["r down within nodes"] < 0.1


def test_the_samples_are_the_last_before_the_freeze_and_a_new_module_starts_after_it():
    records = log(lambda column, down, rng: float(down) + 0.1 * rng.normal())
    rng = np.random.default_rng(1)
    for end in range(1600 + TAU - 1, 2000, TAU):  # the second module follows the hand
        records[end]["misfa"]["y"] = [r["node"][0] + 0.1 * rng.normal() for r in records[end - TAU + 1:end + 1]]
    records[1999]["misfa"]["frozen"] = True
    first, second = frozen_encodings(records)
    assert first["samples"] == 1000 and second["samples"] == 400 and second["step"] == 2000
    assert first["r down within nodes"] > 0.9 and first["r column"] < 0.9
    assert second["r column"] > 0.99 and second["r down within nodes"] < 0.3


def test_the_events_count_attempts_by_an_open_hand_and_the_first_reward():
    actions = ["Hand-close", "Hand-close", "Hand-open", "Hand-close", "East", "Hand-open"]
    grasped = [False, False, False, True, True, False]
    reward = [0, 0, 0, 0, 0, 1.0]
    tilt = [0.0, 1.2, 1.2, 0.0, 0.0, 0.0]
    nodes = [[7, 3], [7, 3], [7, 3], [7, 3], [6, 3], [6, 3]]  # the first close finds the cup down
    records = [{"action": a, "grasped": g, "reward": r, "tilt": t, "node": n}
               for a, g, r, t, n in zip(actions, grasped, reward, tilt, nodes)]
    counts = world_events(records)
    assert counts["grasp attempts"] == counts["attempts at the cup"] == 2 and counts["grasped at the cup"] == 1
    assert counts["grasps"] == 1 and counts["drops"] == 1
    assert counts["topples"] == 1 and counts["falls"] == 1
    assert counts["placed"] == 1 and counts["first external reward"] == 6


def test_the_analysis_prints_a_line_per_run_and_per_frozen_abstraction():
    runs = [{"config": {"seed": s}, "episodes": log(lambda c, d, rng: float(d), seed=s)} for s in (0, 1)]
    text, figures = analysis({"ccsa": runs})
    assert figures == [] and text.count("abstraction 1 frozen at step 1600") == 2 and "ccsa (2 runs)" in text


def test_the_events_are_counted_for_the_option_that_acted():
    from drake_curio.experiments.icub_cup.analysis import option_events

    down = [False, True, True, False, True, False, False, False]
    option = [0, 1, 1, 0, 1, 1, 0, 0]
    grasped = [False, False, False, False, False, False, True, True]
    records = [{"down": d, "tilt": 1.5 if d else 0.0, "grasped": g, "option": o}
               for d, o, g in zip(down, option, grasped)]
    first, target = option_events(records)
    assert (first["steps"], first["falls"], first["grasps"]) == (4, 0, 1)
    assert (target["steps"], target["falls"], target["topples"]) == (4, 2, 2)
    assert target["steps with the cup standing"] == 2 and target["falls per 1000 standing steps"] == 1000


def test_a_target_option_is_dated_by_the_policies_logged_and_counts_the_falls_since_its_freeze():
    from drake_curio.experiments.icub_cup.analysis import option_events, targets_made

    records = log(lambda column, down, rng: float(down) + 0.1 * rng.normal())
    fell = [k for k in range(1600, 1700) if not records[k - 1]["down"] and records[k]["down"]]
    for end in range(TAU - 1, 2000, TAU):
        records[end]["misfa"]["policies"] = [[0] * 100] if end + 1 >= 1700 else []
    made = targets_made(records)
    assert [m["step"] for m in made] == [1700] and made[0]["frozen at"] == 1600
    assert made[0]["falls since the freeze"] == len(fell) > 0
    everything, after = option_events(records)[0], option_events(records, start=1600)[0]
    assert everything["steps"] == 2000 and after["steps"] == 400
    assert after["falls"] == sum(not records[k - 1]["down"] and records[k]["down"] for k in range(1600, 2000))
