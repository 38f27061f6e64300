"""``drake-curio run poppy-tablet --algorithm A``: one learner on the
poppy-tablet world, into a run directory (seed 001 Sec. III-E).

DIR/config.json     every parameter, the package version and git commit
DIR/episodes.jsonl  one line per execution, appended and flushed as it ends:
                    goal episode, strategy, task space, goal, theta, outcome,
                    competence, wall seconds
DIR/evaluation.csv  every ``eval_every`` executions the frozen learner's mean
                    distance to the 441/625/625 evaluation sets per task space
                    and overall (seed 001 Fig. 5); evaluating never changes it
DIR/touches.png     M_start and drawings of the whole run
"""

from __future__ import annotations

import dataclasses as dc
import json
import subprocess
import time
from pathlib import Path

import numpy as np

import drake_curio
from drake_curio.experiments import poppy_tablet_data as data
from drake_curio.experiments.poppy_tablet import PoppyTablet, PoppyTabletConfig
from drake_curio.learning.sgim import Demonstration, Learner, LearnerConfig, Teacher
from drake_curio.learning.tablet import TASK_SPACES, Outcome
from drake_curio.runner.figures import save, touches_figure
from drake_curio.runner.files import EpisodeLog, write_atomic
from drake_curio.runner.random_run import EPISODES_FILE, RunDirectoryInUse

EVALUATION_FILE = "evaluation.csv"


def load_teacher() -> Teacher:
    """The 24-tap teacher of seed 001 (an expert of Omega_1), from package data."""
    stored = data.load(data.TEACHER_FILE)
    demos = [
        Demonstration(np.asarray(d["theta"]), {s: Outcome.from_json(d["outcome"]).task(s) for s in TASK_SPACES})
        for d in stored["demonstrations"]
    ]
    return Teacher("taps", demos, ("omega1",))


def evaluation_sets() -> dict[str, np.ndarray]:
    stored = data.load(data.EVALUATION_FILE)
    return {space: np.asarray(stored[space]) for space in TASK_SPACES}


def _git_commit() -> str | None:
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True,
                              cwd=Path(__file__).resolve().parent).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


@dc.dataclass
class LearningRunSummary:
    episodes: int
    touched: int
    seconds: float
    final_errors: dict[str, float]
    files: list[Path]


def run_learner(world_config: PoppyTabletConfig, learner_config: LearnerConfig, episodes: int, out: Path,
                eval_every: int = 100, progress=None) -> LearningRunSummary:
    out = Path(out)
    if (out / EPISODES_FILE).exists() or (out / "config.json").exists():
        raise RunDirectoryInUse(f"{out} already holds a run; choose another --out")
    config = {
        "experiment": "poppy-tablet",
        "episodes": episodes,
        "eval_every": eval_every,
        "world": dc.asdict(world_config),
        "learner": dc.asdict(learner_config),
        "version": drake_curio.__version__ if hasattr(drake_curio, "__version__") else None,
        "commit": _git_commit(),
    }
    write_atomic(out / "config.json", json.dumps(config, indent=1, default=float) + "\n")
    world = PoppyTablet(world_config)
    teacher = load_teacher()
    learner = Learner(learner_config, world.space.dim, TASK_SPACES, teacher, seed=world_config.seed)
    sets = evaluation_sets()
    columns = ["episode", *TASK_SPACES, "overall"]
    rows = [",".join(columns)]

    def evaluate(n):
        errors = learner.evaluate(sets)
        rows.append(",".join([str(n)] + [f"{errors[c]:.6f}" for c in columns[1:]]))
        write_atomic(out / EVALUATION_FILE, "\n".join(rows) + "\n")
        return errors

    evaluate(0)
    start = time.perf_counter()
    touched, outcomes = 0, []
    with EpisodeLog(out / EPISODES_FILE) as log:
        for episode in range(episodes):
            began = time.perf_counter()
            decision = learner.choose()
            outcome = world.execute(decision.theta)
            vectors = {space: outcome.task(space) for space in TASK_SPACES}
            value = learner.absorb(decision, vectors)
            touched += outcome.touched
            outcomes.append(outcome.to_json())
            log.append({
                "episode": episode,
                "goal_episode": decision.goal_episode,
                "execution": decision.execution,
                "strategy": decision.strategy,
                "task_space": decision.space,
                "goal": None if decision.goal is None else np.round(decision.goal, 6).tolist(),
                "demonstration": decision.demonstration,
                "theta": np.round(decision.theta, 9).tolist(),
                "outcome": outcomes[-1],
                "competence": None if value is None else round(value, 6),
                "wall_seconds": round(time.perf_counter() - began, 6),
            })
            if (episode + 1) % eval_every == 0 or episode + 1 == episodes:
                errors = evaluate(episode + 1)
            if progress:
                progress(episode + 1, episodes)
    seconds = time.perf_counter() - start
    figure = touches_figure(outcomes, world.area, f"{learner_config.algorithm} ({world_config.mode}): "
                                                  f"{touched} of {episodes} touched")
    files = [out / "config.json", out / EPISODES_FILE, out / EVALUATION_FILE, save(figure, out / "touches.png")]
    return LearningRunSummary(episodes, touched, seconds, errors, files)
