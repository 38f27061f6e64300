"""The CCSA experiment on the iCub cup: the world as a stepwise environment
(its state, the external reward), the agent as a system alone, and a run
through the runner that is killed and continued."""

import json

import numpy as np
import pytest
from test_world import FAST, place_cup_in_the_hand

from drake_curio.experiments import get
from drake_curio.experiments.icub_cup.environment import IcubCupEnvironment
from drake_curio.experiments.icub_cup.experiment import CcsaLearnerConfig
from drake_curio.experiments.icub_cup.systems import ACTIONS
from drake_curio.learning.abstraction import ModuleFactory
from drake_curio.learning.ccsa import CcsaAgent, CcsaConfig, CcsaStepwise
from drake_curio.learning.misfa import MisfaConfig
from drake_curio.files import EPISODES_FILE
from drake_curio.runner.learning_run import EVALUATION_FILE, run_learner
from drake_curio.systems.stepwise_controller import StepwiseController

A = {name: [ACTIONS.index(name)] for name in ACTIONS}


def walk(environment, actions):
    for name in actions:
        environment.act(A[name])


def _fresh_copy(environment):
    """A newly built world set to ``environment``'s state (through JSON)."""
    twin = IcubCupEnvironment(FAST)
    twin.state = json.loads(json.dumps(environment.state))
    return twin


def test_a_world_state_read_after_a_topple_goes_on_exactly_in_a_fresh_world():
    """Read with the cup down and the experimenter waiting to restore it,
    set into a newly built world: the same actions give the same images,
    poses and counts, the restoration at the same step."""
    first = IcubCupEnvironment(FAST)
    walk(first, ["Hand-close", "North", "North"] + ["West"] * 6)
    assert first.counts["topples"] == 1
    second = _fresh_copy(first)
    for name in ["East"] * 6 + ["South"]:
        first.act(A[name])
        second.act(A[name])
        np.testing.assert_array_equal(first.sense(), second.sense())
        assert first.state == second.state
    assert first.world.cup_tilt() < 0.05  # put back, in both


def test_a_hand_closed_before_the_cup_came_does_not_grasp_it_after_a_restore():
    """The grasp event's memory is part of the state: a hand that closed
    before the cup was put in it holds nothing, in the world read and in
    its fresh copy alike."""
    first = IcubCupEnvironment(FAST)
    walk(first, ["Hand-close"])
    place_cup_in_the_hand(first.world)
    second = _fresh_copy(first)
    for environment in (first, second):
        walk(environment, ["Hand-close"])
        assert not environment.world.grasped()


def test_a_world_state_read_while_the_cup_is_held_goes_on_exactly_in_a_fresh_world():
    """Read with the weld on and contact filtered: the copy carries the cup
    to a target node and drops it for the reward, as the world read does."""
    first = IcubCupEnvironment(FAST)
    place_cup_in_the_hand(first.world)
    walk(first, ["Hand-close"])
    assert first.world.grasped()
    second = _fresh_copy(first)
    assert second.world.grasped()
    for name in ["East"] * 3 + ["South"] + ["Hand-open"]:
        for environment in (first, second):
            environment.act(A[name])
        np.testing.assert_array_equal(first.sense(), second.sense())
        assert first.state == second.state


def test_a_world_state_that_is_not_this_worlds_is_refused_in_one_line():
    environment = IcubCupEnvironment(FAST)
    values = environment.state
    for bad, says in (({**values, "time": float("nan")}, "whole number of action periods"),
                      ({**values, "time": 0.3}, "whole number of action periods"),
                      ({**values, "discrete": values["discrete"][:2]}, "finite vectors of sizes")):
        with pytest.raises(ValueError, match=says):
            environment.state = bad


def test_dropping_the_held_cup_at_a_target_node_earns_the_external_reward():
    environment = IcubCupEnvironment(FAST)
    world = environment.world
    place_cup_in_the_hand(world)
    walk(environment, ["Hand-close"])
    assert world.grasped() and environment.counts["grasps"] == 1 and environment.sense()[1] == 0
    i, j = environment.node()
    target = environment.targets[0]
    walk(environment, ["West" if target[0] > i else "East"] * abs(target[0] - i))
    walk(environment, ["North" if target[1] > j else "South"] * abs(target[1] - j))
    assert environment.node() == target and world.grasped()
    assert environment.counts["grasps"] == 1 and environment.counts["grasp_attempts"] == 1  # held steps are no grasps
    walk(environment, ["Hand-open"])
    assert not world.grasped() and environment.sense()[1] == 1.0 and environment.counts["placed"] == 1
    walk(environment, ["Hand-open"])
    assert environment.sense()[1] == 0.0  # paid once, for the drop


def test_the_logged_events_count_a_grasp_when_it_begins_not_while_it_lasts():
    from drake_curio.experiments.icub_cup.figures import events

    grasped = [False, True, True, True, False, False, True, True]
    tilt = [0.0, 0.0, 2.0, 2.0, 2.0, 0.0, 0.0, 2.0]
    happened = events([{"grasped": g, "tilt": t, "reward": 0.0} for g, t in zip(grasped, tilt)])
    assert np.flatnonzero(happened["grasps"]).tolist() == [1, 6]
    assert np.flatnonzero(happened["drops"]).tolist() == [4]
    assert np.flatnonzero(happened["topples"]).tolist() == [2, 7]
    rolling = [{"grasped": False, "tilt": t, "down": d, "reward": 0.0}  # a down cup rolling past 45 degrees
               for t, d in zip([0.0, 2.0, 0.5, 2.0, 0.0], [False, True, True, True, False])]
    assert np.flatnonzero(events(rolling)["topples"]).tolist() == [1]


def test_a_drop_away_from_the_targets_earns_nothing():
    environment = IcubCupEnvironment(FAST)
    walk(environment, ["West", "West", "West"])  # off the targets: the start node (3, 2) is one
    place_cup_in_the_hand(environment.world)
    walk(environment, ["Hand-close"])
    assert environment.node() not in environment.targets
    walk(environment, ["Hand-open"])
    assert environment.counts["drops"] == 1 and environment.sense()[1] == 0.0


def test_the_ccsa_agent_system_alone():
    """The agent in a StepwiseController: each event observes the step that
    ended (its move counts and external reward) and sets the motor to an action."""
    agent = CcsaStepwise(CcsaAgent(50, len(ACTIONS), ModuleFactory(50, whitening_components=3),
                                   CcsaConfig(misfa=MisfaConfig(tau=5))))
    controller = StepwiseController(agent, s_len=2 + 6, m_len=1, period=0.5, p_len=1)
    context = controller.CreateDefaultContext()
    sensation = controller.GetInputPort("sensation")
    rng = np.random.default_rng(0)
    sensation.FixValue(context, np.r_[7, 0.0, rng.normal(size=6)])
    controller.ExecuteForcedEvents(context)
    a = int(controller.GetOutputPort("motor").Eval(context)[0])
    assert 0 <= a < len(ACTIONS) and controller.GetOutputPort("prediction").Eval(context)[0] == 7  # never tried
    sensation.FixValue(context, np.r_[12, 1.0, rng.normal(size=6)])
    controller.ExecuteForcedEvents(context)
    held = controller.agent(context).agent
    assert held.moves.sum() == 1 and held.moves[7, a, 12] == 1 and held.external == 1.0
    for _ in range(4):  # the option's tau = 5 steps end: one Curious Dr. MISFA iteration
        sensation.FixValue(context, np.r_[12, 0.0, rng.normal(size=6)])
        controller.ExecuteForcedEvents(context)
    assert len(controller.agent(context).agent.misfa.history) == 1


SMALL = CcsaLearnerConfig(tau=10, whitening_components=4)


class Killed(Exception):
    pass


def _run(out, steps, **kwargs):
    return run_learner(get("icub-cup"), FAST, SMALL, steps, out, eval_every=20, checkpoint_every=15, **kwargs)


def _lines(path):
    return [{k: v for k, v in json.loads(line).items() if k != "wall_seconds"} for line in path.open()]


def test_a_killed_ccsa_run_continues_with_identical_files(tmp_path):
    whole = _run(tmp_path / "whole", 40)
    assert whole.final_errors["misfa_iterations"] == 4
    assert {"ccsa_events.png", "fig8bc_modules.png", "fig11b_internal_reward.png"} <= {p.name for p in whole.files}

    def kill(n, total):
        if n == 26:
            raise Killed

    with pytest.raises(Killed):
        _run(tmp_path / "cut", 40, progress=kill)
    assert len(_lines(tmp_path / "cut" / EPISODES_FILE)) == 26
    resumed = _run(tmp_path / "cut", 40, resume=True)
    assert resumed.resumed_at == 15  # from the checkpoint; steps 16-26 replayed and checked
    assert _lines(tmp_path / "cut" / EPISODES_FILE) == _lines(tmp_path / "whole" / EPISODES_FILE)
    assert (tmp_path / "cut" / EVALUATION_FILE).read_text() == (tmp_path / "whole" / EVALUATION_FILE).read_text()
    record = next(r for r in _lines(tmp_path / "whole" / EPISODES_FILE) if r["misfa"])
    assert len(record["misfa"]["y"]) == 10 and "pixels" not in record and set(record) >= {"action", "node", "tilt"}
    # The replay acts the logged actions again on a new world, each step checked against its line.
    import re

    from drake_curio.runner.replay import replay_run

    page = replay_run(tmp_path / "whole", "30..39").read_text()
    shown = [text for _, text in json.loads(re.search(r"const events=(\[.*?\]);", page).group(1))]
    logged = _lines(tmp_path / "whole" / EPISODES_FILE)[30:40]
    assert [text.split(" · ")[:2] for text in shown] == [[f"step {k} (of 0-39)", f"action {r['action']}"]
                                                         for k, r in zip(range(30, 40), logged)]


def _moved(s, a, columns=10, rows=5):
    """The abstracted state the RoadmapController goes to from s by action a."""
    from drake_curio.experiments.icub_cup.systems import STEPS

    i, j = divmod(s, rows)
    if ACTIONS[a] in STEPS:
        di, dj = STEPS[ACTIONS[a]]
        i, j = min(max(i + di, 0), columns - 1), min(max(j + dj, 0), rows - 1)
    return i * rows + j


def test_the_agent_in_the_closed_loop_diagram_acts_as_through_the_runner():
    """The agent inside the world's Diagram (a StepwiseController whose
    motor drives the roadmap) and the same agent stepped from outside
    (IcubCupEnvironment, the runner's path) take the same actions and
    count the same moves; every move counted, (s, a) -> s', is the
    roadmap's move for a from s."""
    from drake_curio.experiments.icub_cup.world import build_icub_cup, experimenter_event, grasp_event, run_closed_loop

    def agent():
        return CcsaStepwise(CcsaAgent(50, len(ACTIONS), ModuleFactory(50, whitening_components=3),
                                      CcsaConfig(misfa=MisfaConfig(tau=10)), seed=4))

    world = build_icub_cup(FAST, agent=agent())
    run_closed_loop(world, 26, [grasp_event(world), experimenter_event(world)])
    held = world.diagram.GetSubsystemByName("agent")
    inside = held.agent(held.GetMyContextFromRoot(world.simulator.get_context())).agent
    outside = agent()
    environment = IcubCupEnvironment(FAST)  # its first step, from home to the start node, is the Diagram's first period
    s = environment.sense()
    for _ in range(24):
        m, predicted = outside.act(s)
        environment.act(m)
        s_next = environment.sense()
        outside.observe(s, m, predicted, s_next)
        s = s_next
    assert inside.moves.sum() == 24  # events at 1, ..., 25 periods: the first acts only
    np.testing.assert_array_equal(inside.moves, outside.agent.moves)
    counted = np.argwhere(inside.moves > 0)
    assert len({(s, a) for s, a, _ in counted}) > 5
    for s, a, s_next in counted:
        assert s_next == _moved(s, a), f"{ACTIONS[a]} from {divmod(s, 5)} counted as reaching {divmod(s_next, 5)}"


def test_the_model_figures_put_each_augmented_state_at_its_node_and_feature_state(tmp_path):
    from drake_curio.experiments.icub_cup.figures import _grid_rows, model_figures
    from drake_curio.learning.ccsa import augmented_state
    from drake_curio.learning.options import TargetOption

    columns, rows, nodes = 10, 5, 50
    table = np.zeros((nodes * 4, 2))
    for s in range(nodes):
        for bits in np.ndindex(2, 2):
            table[augmented_state(s, list(bits), 2)] = [s, 10 * bits[0] + bits[1]]
    split = _grid_rows(table, columns, rows)
    assert [label for label, _ in split] == ["features --", "features -+", "features +-", "features ++"]
    for index, (_, values) in enumerate(split):
        np.testing.assert_array_equal(values[:, 0], np.arange(nodes))
        np.testing.assert_array_equal(values[:, 1], 10 * (index // 2) + index % 2)
    agent = CcsaAgent(nodes, len(ACTIONS), ModuleFactory(nodes, whitening_components=3), CcsaConfig())
    target = TargetOption(nodes, 2, len(ACTIONS))
    target.observe(target.state(17, 0), 2, target.state(18, 1), [0.0], [1.0])
    agent.targets.append(target)
    files = model_figures(agent, tmp_path)  # no biased option yet: the reward model only
    assert [f.name for f in files] == ["fig12af_target_1_reward.png"] and files[0].stat().st_size > 0
