"""CuriosityController alone (FixValue on its input, run its events) and in the poppy-tablet loop."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from drake_curio.learning.sgim import Learner, LearnerConfig
from drake_curio.experiments.poppy_tablet.tablet import NO_TOUCH, TASK_SPACES, ActiveArea, outcome_of, task_values
from drake_curio.systems.curiosity_controller import NO_DECISION, CuriosityController

PERIOD, SETTLE = 2.5, 0.5


def _controller(algorithm="random"):
    learner = Learner(LearnerConfig(algorithm=algorithm, executions_per_goal=2), 37, TASK_SPACES, seed=0)
    controller = CuriosityController(learner, period=PERIOD, observe=task_values, settle=SETTLE)
    simulator = Simulator(controller)
    context = simulator.get_mutable_context()
    return controller, simulator, context


def test_each_event_absorbs_the_outcome_and_outputs_the_next_policy():
    controller, simulator, context = _controller()
    touch = outcome_of([[0.05, 0.05], [0.1, 0.06]], [0, 0], ActiveArea())
    controller.GetInputPort("outcome").FixValue(context, touch)
    simulator.AdvanceTo(0.1)  # the event at t = 0 only chooses
    held = controller.learner_state(context)
    assert len(held.learner.memory) == 0 and held.pending is not None
    theta0 = controller.GetOutputPort("theta").Eval(context).copy()
    decision = controller.GetOutputPort("decision").Eval(context)
    assert decision.strategy == "random" and decision.goal_episode == 1 and decision.execution == 0
    np.testing.assert_array_equal(theta0, held.pending.theta)
    assert controller.GetOutputPort("episode_start").Eval(context)[0] == pytest.approx(SETTLE)
    simulator.AdvanceTo(PERIOD + 0.1)  # second event: the first episode's outcome is absorbed
    held = controller.learner_state(context)
    assert len(held.learner.memory) == 1 and len(held.learner.memory.outcomes["omega1"]) == 1
    np.testing.assert_allclose(held.learner.memory.thetas[0], theta0)
    assert controller.GetOutputPort("episode_start").Eval(context)[0] == pytest.approx(PERIOD + SETTLE)
    assert not np.array_equal(controller.GetOutputPort("theta").Eval(context), theta0)
    decision = controller.GetOutputPort("decision").Eval(context)
    assert (decision.goal_episode, decision.execution) == (1, 1)  # executions_per_goal = 2
    np.testing.assert_array_equal(decision.theta, controller.GetOutputPort("theta").Eval(context))
    controller.GetInputPort("outcome").FixValue(context, NO_TOUCH)
    simulator.AdvanceTo(2 * PERIOD + 0.1)
    memory = controller.learner_state(context).learner.memory
    assert len(memory) == 2 and len(memory.outcomes["omega1"]) == 1  # a miss reaches no task space


def test_every_output_evaluates_before_the_first_event():
    """An abstract port never holds None (refused as a value by Drake >= 1.58):
    before the first event ``decision`` is NO_DECISION, theta the centre of
    the policy space and no episode has begun."""
    learner = Learner(LearnerConfig(algorithm="random"), 37, TASK_SPACES, seed=0)
    controller = CuriosityController(learner, period=PERIOD, observe=task_values, settle=SETTLE)
    context = controller.CreateDefaultContext()
    assert controller.GetOutputPort("decision").Eval(context) is NO_DECISION
    assert NO_DECISION.execution == -1 and NO_DECISION.strategy == "none"
    np.testing.assert_array_equal(controller.GetOutputPort("theta").Eval(context), np.full(37, 0.5))
    assert controller.GetOutputPort("episode_start").Eval(context)[0] < 0


def test_bad_period_is_refused():
    learner = Learner(LearnerConfig(algorithm="random"), 37, TASK_SPACES)
    with pytest.raises(ValueError, match="settle"):
        CuriosityController(learner, period=0.4, observe=task_values, settle=0.5)


def test_the_learning_loop_runs_inside_the_simulator():
    from drake_curio.experiments.poppy_tablet.world import PoppyTabletConfig, build_curious_poppy

    learner = Learner(LearnerConfig(algorithm="random"), 37, TASK_SPACES, seed=1)
    diagram, controller, _ = build_curious_poppy(learner, PoppyTabletConfig(mode="dynamic", noise=None, tau_max=0.5))
    simulator = Simulator(diagram)
    period = 0.5 + 2 * 0.5
    simulator.AdvanceTo(3 * period + 0.01)
    held = controller.learner_state(controller.GetMyContextFromRoot(simulator.get_context()))
    assert len(held.learner.memory) == 3  # three episodes ended, the fourth is under way
    state = diagram.GetSubsystemByName("poppy_tablet").GetOutputPort("poppy.state")
    poppy = diagram.GetSubsystemByName("poppy_tablet")
    assert np.all(np.isfinite(state.Eval(poppy.GetMyContextFromRoot(simulator.get_context()))))


def test_a_cloned_context_holds_an_independent_learner():
    """The learner's storage is shared between copies (cheap events), yet a
    cloned Context must learn on its own: advance the original and a clone
    with different outcomes and compare."""
    controller, simulator, context = _controller("saggriac")
    controller.GetInputPort("outcome").FixValue(context, NO_TOUCH)
    simulator.AdvanceTo(3 * PERIOD + 0.1)
    clone = context.Clone()
    touch = outcome_of([[0.05, 0.05], [0.1, 0.06]], [0, 0], ActiveArea())
    controller.GetInputPort("outcome").FixValue(clone, touch)
    twin = Simulator(controller, clone)
    twin.AdvanceTo(6 * PERIOD + 0.1)
    simulator.AdvanceTo(6 * PERIOD + 0.1)
    mine, theirs = (controller.learner_state(c).learner.memory for c in (context, clone))
    assert len(mine) == len(theirs) == 6
    assert len(mine.outcomes["omega1"]) == 0 and len(theirs.outcomes["omega1"]) == 3
    np.testing.assert_array_equal(mine.thetas[:3], theirs.thetas[:3])


def test_the_in_simulator_loop_draws_the_tablet_noise_of_the_environment_loop():
    """EpisodeNoise inside the Diagram: per episode the tip offset the
    environment loop draws for the same seed (PoppyTablet's generator)."""
    from drake_curio.experiments.poppy_tablet.tablet import TabletNoise
    from drake_curio.experiments.poppy_tablet.world import PoppyTabletConfig, build_curious_poppy

    config = PoppyTabletConfig(mode="dynamic", tau_max=0.5, seed=7)
    learner = Learner(LearnerConfig(algorithm="random"), 37, TASK_SPACES, seed=1)
    diagram, controller, world = build_curious_poppy(learner, config)
    simulator = Simulator(diagram)
    sensor_context = world.sensor.GetMyContextFromRoot(simulator.get_context())
    rng, offsets = np.random.default_rng(7), []
    period = controller.period
    for episode in range(3):
        simulator.AdvanceTo(episode * period + SETTLE + 0.05)  # the movement under way
        offsets.append(world.sensor.tip_offset(sensor_context).copy())
    expected = [TabletNoise().tip_offset(rng) for _ in range(3)]
    np.testing.assert_allclose(offsets, expected, atol=0)
    assert np.linalg.norm(offsets[0]) > 0 and not np.allclose(offsets[0], offsets[1])


def test_the_in_simulator_loop_and_the_environment_loop_make_the_same_run():
    """SGIM-ACTSCL in dynamic mode, seed 3: the CuriosityController driving the
    Diagram (home reset as a world event at each movement's start, noise from
    EpisodeNoise) and the environment loop (PoppyTablet.execute) give the same
    decisions and the same outcomes, exactly.  p_random 0 with every option
    untried makes the first goal episodes imitations of the teacher, whose
    taps touch the tablet (random policies from the rest pose seldom do)."""
    from drake_curio.experiments.poppy_tablet.experiment import load_teacher
    from drake_curio.experiments.poppy_tablet.tablet import task_values
    from drake_curio.experiments.poppy_tablet.world import PoppyTablet, PoppyTabletConfig, run_curious_poppy

    config, episodes = PoppyTabletConfig(mode="dynamic", seed=3), 6
    learner_config = LearnerConfig(algorithm="sgim-actscl", executions_per_goal=2, p_random=0.0)
    inside = Learner(learner_config, 37, TASK_SPACES, load_teacher(), seed=(3, 1))
    _, controller, simulator = run_curious_poppy(inside, config, episodes)
    memory = controller.learner_state(controller.GetMyContextFromRoot(simulator.get_context())).learner.memory
    world, outside = PoppyTablet(config), Learner(learner_config, 37, TASK_SPACES, load_teacher(), seed=(3, 1))
    for _ in range(episodes):
        decision = outside.choose()
        outside.absorb(decision, task_values(world.execute(decision.theta)))
    assert len(memory) == len(outside.memory) == episodes
    np.testing.assert_array_equal(memory.thetas, outside.memory.thetas)
    touched = 0
    for space in TASK_SPACES:
        np.testing.assert_array_equal(memory.outcomes[space].points, outside.memory.outcomes[space].points)
        touched += len(outside.memory.outcomes[space].points)
    assert touched > 0  # the comparison saw touches, not only misses
