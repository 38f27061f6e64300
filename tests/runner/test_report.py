"""Report pieces on hand-made runs."""

import numpy as np

from drake_curio.runner.report import pair_shares, summary_table


def fake_run(algorithm, pairs, final):
    episodes = [{"strategy": s, "task_space": t, "outcome": {"touched": t is not None}} for s, t in pairs]
    evaluation = {k: np.array([1.0, final]) for k in ("omega1", "omega2", "omega3", "overall")}
    config = {"learner": {"algorithm": algorithm}, "episodes": len(episodes), "eval_every": 100}
    return {"config": config, "algorithm": algorithm, "episodes": episodes, "evaluation": evaluation}


def test_pair_shares_count_executions_per_strategy_and_task_space():
    run = fake_run("sgim-actscl", [("imitation", "omega1")] * 3 + [("autonomous", "omega3")], 0.2)
    assert pair_shares(run) == {("imitation", "omega1"): 0.75, ("autonomous", "omega3"): 0.25}


def test_summary_table_gives_mean_and_spread_over_seeds_of_the_last_evaluation():
    runs = [fake_run("saggriac", [("autonomous", "omega2")] * 2, v) for v in (0.1, 0.3)]
    runs.append(fake_run("random", [("random", None)] * 4, 0.5))
    table = summary_table(runs)
    assert [row["algorithm"] for row in table] == ["random", "saggriac"]
    assert table[1]["overall"] == "0.2000 ± 0.1414" and table[1]["runs"] == 2  # ddof 1
    assert table[1]["overall vs lowest (Welch p)"] == "lowest" and table[0]["overall vs lowest (Welch p)"] == "-"
    assert table[0]["touched"] == "0.0 % ± 0.0"
    assert pair_shares(fake_run("random", [], 0.5)) == {}


def test_share_table_counts_each_window_of_the_pooled_runs():
    from drake_curio.runner.report import share_table

    pairs = [("imitation", "omega1")] * 6 + [("autonomous", "omega3")] * 4
    runs = [fake_run("sgim-actscl", pairs, 0.2), fake_run("sgim-actscl", pairs[::-1], 0.2)]
    rows = share_table(runs, "strategy", window=5)
    assert rows == [{"executions": "0-5", "autonomous": "40 %", "imitation": "60 %"},
                    {"executions": "5-10", "autonomous": "40 %", "imitation": "60 %"}]
    assert share_table(runs, "strategy", algorithm="saggriac") == []
