"""The icub-cup experiment (seed 002, CCSA) on the Experiment interface.

Algorithms (``drake-curio run icub-cup --algorithm A --steps N``):

``ccsa``          the CCSA agent (:mod:`drake_curio.learning.ccsa`) from one
                  exploratory option over the 10 x 5 roadmap (Sec. 6);
``no-curiosity``  the same agent without intrinsic motivation (Sec. 6.3's
                  comparison): one exploratory option rewarded by the
                  external task only.

The world is :class:`~.environment.IcubCupEnvironment` (the external
reward: the cup dropped at a target node).  A step's log line is the
action, the hand's node, the cup's tilt, the grasp, the external reward,
the option that chose the action and, where an option ended (with
curiosity), Curious Dr. MISFA's iteration: the stream, stay/switch, the curiosity reward, the gating, a
freeze, the adaptive module's y and xi per sample (Figs. 8b-c), the
internal reward R_int(s, a) (Fig. 11b), the target options' policies
(Figs. 9b-c, 12g) and, at a freeze, the frozen module's ROC centres per
abstracted state (Fig. 9a).  The policy ``random-walk`` is the perception demo
(:mod:`.perception`).
"""

from __future__ import annotations

import dataclasses as dc
from typing import ClassVar

import numpy as np

from drake_curio.bounds import bounded, check
from drake_curio.experiments.base import StepwiseExperiment, Showcase
from drake_curio.experiments.icub_cup.world import MODES, IcubCupConfig
from drake_curio.learning.ccsa import FIRST_OPTIONS, TARGET_OPTIONS
from drake_curio.learning.misfa import SAMPLE_ERRORS
from drake_curio.learning.presets import AgentConfig, NamedPreset, presets_of

PRESETS = presets_of(
    NamedPreset("ccsa", "CCSA: Curious Dr. MISFA's curiosity reward chooses what to learn (seed 002)"),
    NamedPreset("no-curiosity", "the same agent with the curiosity reward left out (baseline)"),
)
"""The CCSA agent's presets (:mod:`drake_curio.learning.presets`)."""


@dc.dataclass(frozen=True)
class CcsaLearnerConfig(AgentConfig):
    algorithm: str = "ccsa"
    tau: int = bounded(20, ge=1)
    """Steps per option execution (Curious Dr. MISFA's iteration): the
    source's "tau =" lost its digits, read 20 or 30, 20 here (the sweep in
    docs/results/icub-cup.md)."""
    delta: float = bounded(0.03, gt=0)
    """Estimation-error threshold per ROC node, for freezing and gating: the
    source's "delta = ." read 0.2, 0.3, 0.02 or 0.03, 0.03 here (the sweep)."""
    window: int = bounded(20, ge=1)
    """Samples in the window average of the error: the source's one tau."""
    whitening_components: int = bounded(10, ge=1)
    """IncSFA's at most K whitened components (the source: 99 % of the
    variance, "typically between 5-10 ... about 10 dimensions"; 20, the
    former cap, kept the slow feature off the cup, docs/results/icub-cup.md)."""
    mca_rate: float = bounded(0.01, gt=0, lt=0.5)
    """IncSFA's MCA learning rate: the source's ".1" (Sec. 6) reads 0.1, 0.01 or 0.001 (its digits 0, 2, 3 were
    lost; docs/results/icub-cup.md, the source's numbers), 0.01 here (the sweep)."""
    sample_error: str = bounded("per-node", choices=SAMPLE_ERRORS)
    """How Curious Dr. MISFA reads a sample's estimation error for gating and
    freezing (:attr:`~drake_curio.learning.misfa.MisfaConfig.sample_error`)."""
    target_option: str = bounded("when-stable", choices=TARGET_OPTIONS)
    """When a frozen abstraction's target option is made: once its models
    are stable (seed 002 Alg. 2 l. 10-20), once they are and its feature
    state has changed (``after-bottleneck``) or, as before, at the freeze
    (:class:`~drake_curio.learning.ccsa.CcsaConfig`)."""
    first_option: str = bounded("random-walk", choices=FIRST_OPTIONS)
    """The first exploratory option: a random walk throughout, as seed 002
    Sec. 6 defines the experiment's one input option ("O^e = {O^e_1}, which
    is a random-walk in the icub's abstracted-state space"), or Sec. 5.1's
    LSPI-Exploration (the former reading: after the freeze it kept the hand
    from the cup, docs/results/icub-cup.md;
    :class:`~drake_curio.learning.ccsa.CcsaConfig`)."""
    presets: ClassVar[dict[str, NamedPreset]] = PRESETS

    def __post_init__(self):
        self.check_algorithm()
        check(self)
        self.misfa()  # its own checks

    def misfa(self):
        from drake_curio.learning.misfa import MisfaConfig

        return MisfaConfig(delta=self.delta, tau=self.tau, window=self.window, sample_error=self.sample_error)


class IcubCup(StepwiseExperiment):
    name = "icub-cup"
    description = "iCub, table and a light cup the hand topples; slow features from the eye cameras (seed 002)"
    showcase = Showcase(
        "seed 002: CCSA (Curious Dr. MISFA)", "icub-cup", "icub-cup.md", "figures/icub-cup/first_external_reward.png",
        "Steps to the first external reward (the cup placed) in 20 000-step runs of CCSA (two seeds) and of the "
        "same agent without curiosity (three), fast mode; hollow: none within the run.",
        ("drake-curio compare icub-cup --algorithms ccsa,no-curiosity --seeds 3 --actions 20000 --jobs 2 --mode fast "
         "--out runs/icub-cup",),
        replay=("ccsa", 12))
    config_type = IcubCupConfig
    learner_config_type = CcsaLearnerConfig
    modes = MODES
    presets = tuple(PRESETS)
    policies = ("random-walk",)

    def build_roadmap(self, out=None) -> str:
        """``drake-curio trm build``: solve the roadmap, store it (default:
        the experiment's data file) and say what was done."""
        import time

        from drake_curio.experiments.icub_cup.roadmap import DATA, build_roadmap, save_roadmap

        began = time.perf_counter()
        roadmap = build_roadmap()
        save_roadmap(roadmap, out or DATA)
        spec = roadmap.spec
        return (f"{out or DATA}: {spec.columns} x {spec.rows} nodes solved by {roadmap.solver} in "
                f"{time.perf_counter() - began:.1f} s, every constraint checked by forward kinematics")

    def run_policy(self, policy, config, steps, out, html=False):
        from drake_curio.experiments.icub_cup.perception import run_random_walk

        return run_random_walk(config, steps, out, html=html)

    # -- the learner and its world ----------------------------------------------------
    def make_world(self, config):
        from drake_curio.experiments.icub_cup.environment import IcubCupEnvironment

        return IcubCupEnvironment(config)

    def make_learner(self, config, learner_config, seed):
        from drake_curio.experiments.icub_cup.roadmap import load_roadmap
        from drake_curio.experiments.icub_cup.systems import ACTIONS
        from drake_curio.learning.abstraction import ModuleFactory
        from drake_curio.learning.ccsa import CcsaAgent, CcsaConfig, CcsaStepwise

        spec = load_roadmap().spec
        n = spec.columns * spec.rows
        seed = int(np.random.SeedSequence(seed).generate_state(1)[0])  # IncSFA takes an integer seed
        factory = ModuleFactory(n, whitening_components=learner_config.whitening_components,
                                mca_rate=learner_config.mca_rate, dtype="float32", seed=seed)
        ccsa = CcsaConfig(misfa=learner_config.misfa(), curiosity=learner_config.algorithm == "ccsa",
                          target_option=learner_config.target_option, first_option=learner_config.first_option)
        return CcsaStepwise(CcsaAgent(n, len(ACTIONS), factory, ccsa, seed=seed))

    def replay_station(self, config):
        from drake_curio.experiments.icub_cup.world import drawn_station

        return drawn_station(config)

    def replay_step(self, world, record, frame_every: float = 1 / 30):
        """The logged action acted again: the abstracted state after it, the
        node, the cup's tilt, the grasp and the external reward, and the
        step's motion (the plant's positions at 30 frames a simulated second:
        a topple shows as the cup falls)."""
        from drake_curio.experiments.icub_cup.systems import ACTIONS
        from drake_curio.scenes.viewing import FrameRecorder

        plant, began = world.world.plant, world.context.get_time()
        recorder = FrameRecorder(frame_every)
        recorder.add(began, plant.GetPositions(world.world.plant_context()))
        with recorder.monitoring(world.world.simulator, plant) as frames:
            world.act([ACTIONS.index(record["action"])])
        frames.append((world.context.get_time(), plant.GetPositions(world.world.plant_context()).copy()))
        again = {"action": record["action"], **_world_fields(world, world.sense())}
        return again, [(t - began, q) for t, q in frames]

    def step_record(self, agent, world, s, m, predicted, observed) -> dict:
        from drake_curio.experiments.icub_cup.systems import ACTIONS

        ccsa = agent.agent
        record = {"s": int(s[0]), "action": ACTIONS[int(m[0])], "predicted": int(predicted[0]),
                  **_world_fields(world, observed), "option": agent.option, "misfa": None}
        last = agent.last
        if last is not None and ccsa.config.curiosity:
            misfa = ccsa.misfa
            record["misfa"] = {
                **{k: last[k] for k in ("stream", "action", "gated", "frozen")},
                "reward": round(float(last["reward"]), 9),
                "y": np.round(last.get("outputs", []), 6).tolist(),
                "xi": np.round(last.get("errors", []), 6).tolist(),
                "module_samples": last.get("module_samples"),
                "internal_reward": np.round(misfa.internal_reward, 9).tolist(),
                "epsilon": round(misfa.epsilon, 9),
                "delta": ccsa.config.misfa.delta,
                "policies": [target.policy.tolist() for target in ccsa.targets],
            }
            if last["frozen"]:  # the frozen module's ROC centres per abstracted state (Fig. 9a)
                module = misfa.frozen[-1][0]
                record["misfa"]["centres"] = [np.round(node.centres[:, 0], 6).tolist() for node in module.roc.nodes]
        return record

    def evaluate(self, agent, config, seed) -> dict[str, float]:
        ccsa = agent.agent
        return {"frozen_abstractions": float(len(ccsa.misfa.frozen)), "options": float(len(ccsa.options)),
                "external_reward": float(ccsa.external), "misfa_iterations": float(len(ccsa.misfa.history))}

    def analysis(self, groups, at=None, figures=None):
        """The world's events and what each frozen abstraction encodes, per
        run (:mod:`drake_curio.experiments.icub_cup.analysis`)."""
        from drake_curio.experiments.icub_cup.analysis import analysis

        return analysis(groups, at, figures)

    def run_figures(self, records, config, out, label):
        from drake_curio.experiments.icub_cup.figures import ccsa_figures

        return ccsa_figures(records, out, label)

    def report_figures(self, groups):
        from drake_curio.experiments.icub_cup.figures import report_figures

        return report_figures(groups)


def _world_fields(world, observed) -> dict:
    """What a step's log line says of the world after it (the step's record
    and its replay's check): the abstracted state, the node, the cup's tilt,
    whether it is down (the experimenter's criterion: toppled or off its
    place), the grasp and the external reward."""
    cup = world.world.cup_pose()
    return {"s_next": int(observed[0]), "node": list(world.node()), "tilt": round(world.world.cup_tilt(), 6),
            "down": bool(world.world.experimenter.cup_down(cup)), "grasped": world.world.grasped(),
            "reward": float(observed[1])}


EXPERIMENT = IcubCup()
