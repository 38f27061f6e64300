"""The playroom (seed 004 Sec. 4.2): the rules, the Drake systems alone, the
dynamic world against the kinematic one, the world's state, the IAC agent
inside the Diagram against the runner's path, and a killed run continued."""

import json

import numpy as np
import pytest

from drake_curio.experiments import get
from drake_curio.experiments.playroom import toy
from drake_curio.experiments.playroom.world import (DynamicPlayroom, KinematicPlayroom, PlayroomConfig,
                                                    build_playroom, make_environment, motor_bounds, sensory_bounds)
from drake_curio.learning import agents
from drake_curio.learning.iac import IacAgent, IacConfig
from drake_curio.files import EPISODES_FILE
from drake_curio.runner.learning_run import EVALUATION_FILE, run_learner

KINEMATIC = PlayroomConfig(mode="kinematic")


def test_a_move_is_clipped_to_the_largest_step_and_stopped_by_the_walls():
    np.testing.assert_allclose(toy.move([1.0, 1.0], [0.5, -0.1]), [1.3, 0.9])
    np.testing.assert_allclose(toy.move([1.8, 0.2], [0.3, -0.3]), [toy.HIGH, toy.LOW])
    assert toy.distance([0.0, 0.0, 5.0], [3.0, 4.0, -1.0]) == 5.0  # on the floor: x, y only


def test_the_bands_and_the_toys_three_answers():
    assert [toy.band(f) for f in (0.0, 0.33, 1 / 3, 0.5, 2 / 3, 1.0)] == [0, 0, 1, 1, 2, 2]
    assert [toy.answer(f) for f in (0.1, 0.5, 0.9)] == ["random", "still", "jump"]
    assert toy.answer(0.1, ("jump", "still"), (0.5,)) == "jump"
    robot, target = np.array([0.4, 0.6]), np.array([1.5, 0.5])
    moved, follows = toy.react("random", target, False, robot, seed=3, step=7)
    np.testing.assert_array_equal(moved, toy.random_position(3, 7))
    assert not follows and not np.allclose(moved, toy.random_position(3, 8))
    assert toy.LOW <= moved.min() and moved.max() <= toy.HIGH
    stays, follows = toy.react("still", target, False, robot, 3, 7)
    np.testing.assert_array_equal(stays, target)
    assert not follows
    _, follows = toy.react("jump", target, False, robot, 3, 7)
    assert follows
    # after a jump the toy is at the robot: staying keeps it there, not at the old target
    stays, follows = toy.react("still", target, True, robot, 3, 8)
    np.testing.assert_array_equal(stays, robot)
    with pytest.raises(ValueError, match="band_edges=.*must rise strictly"):
        PlayroomConfig(band_edges=(0.7, 0.3))
    with pytest.raises(ValueError, match="each must be one of"):
        PlayroomConfig(behaviours=("random", "dance", "jump"))


def test_the_kinematic_toy_world():
    world = KinematicPlayroom(KINEMATIC, living=True)
    np.testing.assert_allclose(world.sense(), [np.hypot(0.5, 0.5)])
    world.act([0.2, 0.0, 0.9])  # jump: d = 0 where the robot ends
    assert world.behaviour == "jump" and world.sense()[0] == 0.0
    world.act([0.1, 0.1, 0.5])  # still: it stays where it jumped to
    np.testing.assert_allclose(world.toy(), [1.2, 1.0])
    np.testing.assert_allclose(world.sense(), [np.hypot(0.1, 0.1)])
    world.act([0.0, 0.0, 0.1])  # random
    np.testing.assert_array_equal(world.toy(), toy.random_position(0, 2))
    static = KinematicPlayroom(KINEMATIC, living=False)
    static.act([0.3, -0.3])
    np.testing.assert_allclose(static.sense(), [1.3, 0.7, np.hypot(0.2, 0.2)])


def test_the_living_toy_system_alone():
    """The LeafSystem's periodic update and output, with the robot and the
    whistle fixed: each band's answer, and following the robot."""
    from drake_curio.experiments.playroom.systems import LivingToy

    system = LivingToy(1.0, [1.5, 0.5], seed=2)
    context = system.CreateDefaultContext()
    system.GetInputPort("robot_state").FixValue(context, [0.4, 0.6, 0.0, 0.0])

    def answer(f, time):
        context.SetTime(time)
        system.GetInputPort("whistle").FixValue(context, [f])
        context.SetDiscreteState(system.EvalUniquePeriodicDiscreteUpdate(context).value())
        return system.GetOutputPort("desired_state").Eval(context)[:2]

    np.testing.assert_array_equal(answer(0.5, 0.0), [1.5, 0.5])  # still
    np.testing.assert_array_equal(answer(0.1, 3.0), toy.random_position(2, 3))  # random, drawn for step 3
    np.testing.assert_array_equal(answer(0.9, 4.0), [0.4, 0.6])  # jump: at the robot
    system.GetInputPort("robot_state").FixValue(context, [1.0, 1.1, 0.0, 0.0])
    np.testing.assert_array_equal(system.GetOutputPort("desired_state").Eval(context)[:2], [1.0, 1.1])  # follows
    np.testing.assert_array_equal(answer(0.5, 5.0), [1.0, 1.1])  # still: stays where it was


def test_the_dynamic_world_follows_the_kinematic_rules_step_by_step():
    """From the same position, one step of the simulated world against the
    kinematic one: free moves agree to a micrometre, moves into a wall to
    half a millimetre (the contact's give), and the toy's answer too."""
    rng = np.random.default_rng(5)
    dynamic, kinematic = DynamicPlayroom(PlayroomConfig(), True), KinematicPlayroom(KINEMATIC, True)
    free, wall = [], []
    for _ in range(40):
        m = rng.uniform(*motor_bounds(True))
        m[:2] *= 2  # some moves beyond the largest step (clipped by both)
        kinematic.state = {**kinematic.state, "robot": dynamic.robot().tolist()}
        dynamic.act(m)
        kinematic.act(m)
        at_wall = np.any(np.isclose(kinematic.robot(), toy.LOW) | np.isclose(kinematic.robot(), toy.HIGH))
        (wall if at_wall else free).append(abs(dynamic.sense()[0] - kinematic.sense()[0]))
        assert np.abs(dynamic.robot() - kinematic.robot()).max() < (5e-4 if at_wall else 1e-5)
        assert dynamic.behaviour == kinematic.behaviour
    assert len(wall) >= 5 and len(free) >= 5
    assert max(free) < 1e-5 and max(wall) < 5e-4


@pytest.mark.parametrize("living", [False, True])
def test_a_world_state_goes_on_exactly_in_a_fresh_world(living):
    rng = np.random.default_rng(1)
    for config in (PlayroomConfig(), KINEMATIC):
        world = make_environment(config, living)
        for m in rng.uniform(*motor_bounds(living), size=(6, 3 if living else 2)):
            world.act(m)
        twin = make_environment(config, living)
        twin.state = json.loads(json.dumps(world.state))
        for m in rng.uniform(*motor_bounds(living), size=(5, 3 if living else 2)):
            world.act(m)
            twin.act(m)
            np.testing.assert_array_equal(twin.sense(), world.sense())
            np.testing.assert_array_equal(twin.toy(), world.toy())
    with pytest.raises(ValueError, match="discrete groups are not"):
        DynamicPlayroom(PlayroomConfig(), living).state = {"steps": 1, "behaviour": None, "discrete": [[0.0]]}
    with pytest.raises(ValueError, match="behaviour 'dance' is not a toy behaviour"):
        KinematicPlayroom(KINEMATIC, living).state = {"steps": 0, "robot": [1, 1], "target": [1, 1],
                                                      "follows": False, "behaviour": "dance"}
    with pytest.raises(ValueError, match="are not two finite positions"):
        KinematicPlayroom(KINEMATIC, living).state = {"steps": 0, "robot": [1.0], "target": [1, 1],
                                                      "follows": False, "behaviour": None}


def _agent(living, seed=3):
    config = IacConfig(max_exemplars=20, tau=5, theta=5, candidates=20)
    return IacAgent(config, *sensory_bounds(living), *motor_bounds(living), seed=seed)


def test_the_agent_in_the_closed_loop_diagram_acts_as_through_the_runner():
    """IAC inside the Diagram (a StepwiseController whose motor drives the
    robot and the whistle) and the same agent stepped from outside
    (DynamicPlayroom, the runner's path) make the same moves and the same
    regions."""
    world = build_playroom(PlayroomConfig(), living=True, agent=_agent(True))
    world.simulator.AdvanceTo(30.5)  # events at 0, 1, ..., 30 s: 30 steps observed
    held = world.diagram.GetSubsystemByName("agent")
    inside = held.agent(held.GetMyContextFromRoot(world.simulator.get_context()))
    outside = _agent(True)
    agents.run_stepwise(outside, DynamicPlayroom(PlayroomConfig(), True), 30)
    assert inside.steps == outside.steps == 30 and len(inside.tree.leaves()) > 1
    assert [r.split for r in inside.tree.leaves()] == [r.split for r in outside.tree.leaves()]
    for mine, theirs in zip(inside.tree.leaves(), outside.tree.leaves()):
        np.testing.assert_allclose([e[1] for e in mine.entries], [e[1] for e in theirs.entries], atol=1e-12)
        np.testing.assert_allclose(mine.errors, theirs.errors, atol=1e-12)


class Killed(Exception):
    pass


def _run(out, steps, **kwargs):
    return run_learner(get("playroom-toy"), KINEMATIC, IacConfig(max_exemplars=30, tau=5, theta=5), steps, out,
                       eval_every=20, checkpoint_every=25, **kwargs)


def _lines(path):
    return [{k: v for k, v in json.loads(line).items() if k != "wall_seconds"} for line in path.open()]


def test_a_killed_playroom_run_continues_with_identical_files(tmp_path):
    whole = _run(tmp_path / "whole", 90)
    assert {"fig4_1_regions.png", "fig4_2_region_errors.png", "fig4_3_bands.png", "regions.png"} <= {
        p.name for p in whole.files}

    def kill(n, total):
        if n == 61:
            raise Killed

    with pytest.raises(Killed):
        _run(tmp_path / "cut", 90, progress=kill)
    resumed = _run(tmp_path / "cut", 90, resume=True)
    assert resumed.resumed_at == 50
    lines = _lines(tmp_path / "whole" / EPISODES_FILE)
    assert _lines(tmp_path / "cut" / EPISODES_FILE) == lines
    assert (tmp_path / "cut" / EVALUATION_FILE).read_text() == (tmp_path / "whole" / EVALUATION_FILE).read_text()
    assert lines[-1]["regions"] > 1 and sum(line["split"] is not None for line in lines) == lines[-1]["regions"] - 1
    assert {line["behaviour"] for line in lines} == set(toy.BEHAVIOURS)


def test_the_figures_rebuild_the_partition_and_the_error_lists_from_the_log(tmp_path):
    """final_paths and region_errors against the agent's own tree at the end."""
    from drake_curio.experiments.playroom.figures import final_paths, region_errors

    experiment = get("playroom-toy")
    agent, world = _agent(True, seed=8), KinematicPlayroom(KINEMATIC, True)
    records = []
    agents.run_stepwise(agent, world, 120, record=lambda k, s, m, p, o: records.append(
        json.loads(json.dumps(experiment.step_record(agent, world, s, m, p, o)))))
    leaves = agent.tree.leaves()
    assert len(leaves) > 3
    for record, path in zip(records, final_paths(records)):
        assert agent.tree.path(np.r_[record["s"], record["m"]]) == path
    errors = region_errors(records)
    assert set(errors) == {agent.tree.path(leaf.entries[0][0]) for leaf in leaves}
    for leaf in leaves:
        np.testing.assert_allclose(errors[agent.tree.path(leaf.entries[0][0])], leaf.errors, rtol=0, atol=1e-12)


def test_the_test_errors_fall_where_there_is_something_to_learn():
    """The evaluation's test errors: in the static room a trained agent
    predicts far better than a fresh one (which predicts no change); with
    the living toy the jump band is learnt, the random band is not."""
    from drake_curio.experiments.playroom.experiment import test_errors

    def agent(living):
        return IacAgent(IacConfig(), *sensory_bounds(living), *motor_bounds(living), seed=0)

    fresh, trained = agent(False), agent(False)
    agents.run_stepwise(trained, KinematicPlayroom(KINEMATIC, False), 1500)
    before, after = test_errors(fresh, KINEMATIC, False), test_errors(trained, KINEMATIC, False)
    assert after["test_error"] < 0.3 * before["test_error"]
    living = agent(True)
    agents.run_stepwise(living, KinematicPlayroom(KINEMATIC, True), 1500)
    errors = test_errors(living, KINEMATIC, True)
    assert errors["test_error_jump"] < 0.2 * errors["test_error_random"] and errors["test_error_random"] > 0.1
