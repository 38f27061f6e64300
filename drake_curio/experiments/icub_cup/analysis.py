"""Seed 002's findings read from finished icub-cup runs (``drake-curio
analyse``): per run, the world's events (falls of the cup, topples, grasp
attempts and grasps -- the source's "77 out of 91 total attempts", Sec.
6.2 -- drops, placements and the step of the first external reward, Sec.
6.3) and each abstraction Curious Dr. MISFA froze, in order: when, on
which stream, and what its slow feature follows -- |r| with "cup down"
(the experimenter's criterion), over all samples and within the hand's
nodes (how its ROC nodes see it), and with the hand's column and row
(Figs. 8-9, 11: the topple abstraction encodes the cup, not the arm).

A frozen module's outputs are those the log holds of it while it was the
adaptive module: each Curious Dr. MISFA iteration's ``y`` (one value per
sample of the option's execution, the samples being the iteration's last
steps).
"""

from __future__ import annotations

import numpy as np

ENCODING_SAMPLES = 1000
"""The adaptive module's last samples before its freeze that its encoding is measured on."""


CUP_NODE = (7, 3)
"""The roadmap node nearest the cup's place, where a grasp of the standing cup is tried."""


def step_events(records: list[dict]) -> dict[str, np.ndarray]:
    """Per step of a log: whether the cup is down after it (the log's
    ``down``, the experimenter's criterion; logs without it: the tilt),
    whether it stood before it, whether the step made it fall, made it
    topple (its tilt passing 45 degrees from standing, the log's ``tilt``
    in radians), whether the cup is held after it, and whether the step
    began or ended a grasp."""
    from drake_curio.experiments.icub_cup.systems import TOPPLED

    down = np.array([r.get("down", r["tilt"] > TOPPLED) for r in records], dtype=bool)
    tilted = np.array([r["tilt"] > TOPPLED for r in records], dtype=bool)
    grasped = np.array([r["grasped"] for r in records], dtype=bool)
    standing, held_before = ~np.r_[False, down[:-1]], np.r_[False, grasped[:-1]]
    return {"down": down, "standing": standing, "fell": down & standing, "toppled": tilted & standing,
            "grasped": grasped, "held before": held_before, "grasp": grasped & ~held_before,
            "drop": ~grasped & held_before}


def world_events(records: list[dict]) -> dict[str, int | None]:
    """The counts of one run's log (module docstring, :func:`step_events`).
    A grasp attempt is a Hand-close by an open, empty hand (anywhere; "at
    the cup": at :data:`CUP_NODE`, and how many of those grasped)."""
    happened = step_events(records)
    attempts, at_cup, closed = [], [], False  # the hand starts open
    for k, record in enumerate(records):
        if record["action"] == "Hand-close" and not closed and not happened["held before"][k]:
            attempts.append(k)
            if tuple(record["node"]) == CUP_NODE:
                at_cup.append(k)
        if record["action"] in ("Hand-close", "Hand-open"):
            closed = record["action"] == "Hand-close"
    rewarded = [k for k, r in enumerate(records) if r["reward"] > 0]
    return {"steps": len(records), "falls": int(happened["fell"].sum()), "topples": int(happened["toppled"].sum()),
            "grasp attempts": len(attempts), "attempts at the cup": len(at_cup),
            "grasped at the cup": int(sum(happened["grasped"][k] for k in at_cup)),
            "grasps": int(happened["grasp"].sum()), "drops": int(happened["drop"].sum()),
            "placed": len(rewarded), "first external reward": rewarded[0] + 1 if rewarded else None}


def option_events(records: list[dict], start: int = 0, stop: int | None = None) -> list[dict]:
    """Per option (the log's ``option``: 0 the first exploratory option,
    then each frozen abstraction's target option and its two reuse
    options, Sec. 5.4): the steps it chose, the falls, topples and grasps
    its actions caused, and its falls per 1000 of its steps that began
    with the cup standing -- whether an option that runs a topple skill
    (Sec. 6.1) topples the cup sooner than the first option's random walk
    does.  Over the steps ``start`` .. ``stop`` (0-based, stop excluded)."""
    happened = step_events(records)
    option = np.array([r.get("option", 0) for r in records], dtype=int)
    span = np.zeros(len(records), dtype=bool)
    span[start:stop] = True
    rows = []
    for o in range(option.max() + 1 if len(option) else 0):
        mine = (option == o) & span
        up, falls = int((mine & happened["standing"]).sum()), int((happened["fell"] & mine).sum())
        rows.append({"option": o, "steps": int(mine.sum()), "steps with the cup standing": up, "falls": falls,
                     "topples": int((happened["toppled"] & mine).sum()), "grasps": int((happened["grasp"] & mine).sum()),
                     "falls per 1000 standing steps": 1000 * falls / up if up else float("nan")})
    return rows


def targets_made(records: list[dict]) -> list[dict]:
    """Each target option in the order made (Alg. 2 l. 10-20): the step
    (1-based) of the option end at which the log's policies first hold it,
    and the falls of the cup since its abstraction was frozen -- whether it
    was made from models that had seen the bottleneck."""
    fell = step_events(records)["fell"]
    frozen, made = [], []
    for k, record in enumerate(records):
        misfa = record.get("misfa")
        if not misfa:
            continue
        if misfa["frozen"]:
            frozen.append(k)
        while len(misfa.get("policies") or []) > len(made) and len(made) < len(frozen):
            f = frozen[len(made)]
            made.append({"step": k + 1, "frozen at": f + 1, "falls since the freeze": int(fell[f + 1:k + 1].sum())})
    return made


def phase_lengths(flags: np.ndarray) -> tuple[float, float]:
    """The mean length (steps) of the runs of False, then of True, in a
    sequence of flags (the cup up, the cup down)."""
    runs = np.split(flags, np.flatnonzero(np.diff(flags.astype(int))) + 1)
    off, on = [len(x) for x in runs if not x[0]], [len(x) for x in runs if x[0]]
    return float(np.mean(off)) if off else float("nan"), float(np.mean(on)) if on else float("nan")


def correlation(a: np.ndarray, b: np.ndarray) -> float:
    """|r| of two series; NaN where either is constant."""
    if np.std(a) == 0 or np.std(b) == 0:
        return float("nan")
    return abs(float(np.corrcoef(a, b)[0, 1]))


def within_groups(values: np.ndarray, groups: np.ndarray) -> np.ndarray:
    """``values`` less their mean in each group (each hand node, as the ROC
    nodes see a feature)."""
    out = values.astype(float).copy()
    for g in np.unique(groups):
        out[groups == g] -= out[groups == g].mean()
    return out


def frozen_encodings(records: list[dict], samples: int = ENCODING_SAMPLES) -> list[dict]:
    """Each frozen abstraction in the order frozen (module docstring): the
    step of its freeze, its stream, and |r| of its last ``samples`` outputs
    with cup down (overall and within nodes) and with the hand's column i
    and row j."""
    down_after = step_events(records)["down"].astype(float)
    frozen, pending = [], []  # pending: (step index, y) of the current adaptive module
    for k, record in enumerate(records):
        misfa = record.get("misfa")
        if not misfa:
            continue
        y = misfa.get("y") or []
        first = k - len(y) + 1
        pending += [(first + n, value) for n, value in enumerate(y) if first + n >= 0]
        if not misfa["frozen"]:
            continue
        steps, y = (np.array(v) for v in zip(*pending[-samples:])) if pending else (np.zeros(0, int), np.zeros(0))
        down = down_after[steps.astype(int)]
        node = np.array([records[s]["node"] for s in steps]).reshape(-1, 2)
        index = node[:, 0] * 100 + node[:, 1]
        frozen.append({"step": k + 1, "stream": misfa["stream"], "samples": len(y),
                       "r down": correlation(y, down),
                       "r down within nodes": correlation(within_groups(y, index), within_groups(down, index)),
                       "r column": correlation(y, node[:, 0]), "r row": correlation(y, node[:, 1])})
        pending = []
    return frozen


def _seed(run: dict):
    config = run["config"]
    return config.get("world", {}).get("seed", config.get("seed", "?"))


def analysis(groups: dict[str, list[dict]], at=None, figures=None) -> tuple[str, list]:
    """Printable tables over the runs of each algorithm: a line of events
    per run, then each run's frozen abstractions."""
    lines = []
    for algorithm, runs in groups.items():
        lines.append(f"{algorithm} ({len(runs)} run{'s' if len(runs) != 1 else ''})")
        keys = ("steps", "falls", "topples", "grasp attempts", "grasps", "drops", "placed", "first external reward")
        lines.append("  " + " | ".join(f"{key:>9s}" if len(key) <= 9 else key for key in ("seed",) + keys))
        for run in runs:
            counts = world_events(run["episodes"])
            cells = [str(_seed(run))] + ["-" if counts[k] is None else str(counts[k]) for k in keys]
            lines.append("  " + " | ".join(f"{c:>9s}" for c in cells))
        for run in runs:
            encodings = frozen_encodings(run["episodes"])
            seed = _seed(run)
            lines.append(f"  seed {seed}, per option: " + "; ".join(
                f"{o['option']}: {o['steps']} steps ({o['steps with the cup standing']} with the cup standing), "
                f"{o['falls']} falls ({o['falls per 1000 standing steps']:.1f} per 1000 standing steps), "
                f"{o['grasps']} grasps" for o in option_events(run["episodes"])))
            for n, made in enumerate(targets_made(run["episodes"])):
                lines.append(f"  seed {seed}: target option {n + 1} made at step {made['step']}, "
                             f"{made['falls since the freeze']} falls after its abstraction's freeze")
            if not encodings:
                lines.append(f"  seed {seed}: no abstraction frozen")
            for n, e in enumerate(encodings):
                lines.append(f"  seed {seed}: abstraction {n + 1} frozen at step {e['step']} on stream {e['stream']} "
                             f"({e['samples']} samples): |r| cup down {e['r down']:.2f} (within nodes "
                             f"{e['r down within nodes']:.2f}), hand column {e['r column']:.2f}, row {e['r row']:.2f}")
    return "\n".join(lines), []
