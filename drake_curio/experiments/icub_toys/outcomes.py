"""What the trials of a run did to the toy, from its log (each trial's
settled pose, ``outcome.pose``: x, y, z, roll, pitch, yaw): issue 31's
checks of the strategies' outcomes, that a push slides and turns a toy but
leaves it on its side, that only take-lift-drop turns it over, and how
often the arm sweeps a toy out of reach.

A trial's *before* is the previous trial's settled pose when that trial
ended with the same toy on the table (the toy was not switched, nor put
back after being lost); a trial with no before (the caregiver's
presentations, the first trial on a toy) is not counted.
"""

from __future__ import annotations

import numpy as np

SIDE_CHANGE = 45.0
"""Degrees the toy's up direction (in its own frame) must turn for the toy to rest on another side."""


def up_in_toy(pose) -> np.ndarray:
    """The world's upward direction in the toy's frame, from (roll, pitch, yaw): R = Rz Ry Rx, up = R^T e_z."""
    roll, pitch = pose[3], pose[4]
    return np.array([-np.sin(pitch), np.cos(pitch) * np.sin(roll), np.cos(pitch) * np.cos(roll)])


def degrees_between(a, b) -> float:
    """Degrees between two unit vectors."""
    return float(np.degrees(np.arccos(np.clip(np.dot(a, b), -1.0, 1.0))))


def side_turn(before, after) -> float:
    """Degrees between the toy's up directions in its frame before and after."""
    return degrees_between(up_in_toy(before), up_in_toy(after))


def trial_changes(records: list[dict]) -> list[dict]:
    """Per trial with a before (module docstring): its strategy, toy, the turn of its side (degrees), the
    distance its toy moved on the table (m), and whether it ended out of reach."""
    changes, previous = [], None
    for record in records:
        outcome = record["outcome"]
        if (previous is not None and record["strategy"] != "ask" and not outcome["switched"]
                and previous["outcome"]["toy"] == outcome["toy"] and not previous["outcome"]["lost"]):
            before, after = previous["outcome"]["pose"], outcome["pose"]
            changes.append({"strategy": record["strategy"], "toy": outcome["toy"], "moved": bool(outcome["moved"]),
                            "turn": side_turn(before, after), "lost": bool(outcome["lost"]),
                            "distance": float(np.hypot(after[0] - before[0], after[1] - before[1]))})
        previous = record
    return changes


def outcome_shares(records: list[dict], strategy: str) -> dict[str, float]:
    """For ``strategy``'s trials that acted and had a before: their number, the share that left the toy on
    another side (a turn over SIDE_CHANGE), the share that ended out of reach, and the median distance."""
    chosen = [c for c in trial_changes(records) if c["strategy"] == strategy and c["moved"]]
    if not chosen:
        return {"trials": 0, "side_changed": np.nan, "lost": np.nan, "distance": np.nan}
    return {"trials": len(chosen), "side_changed": float(np.mean([c["turn"] > SIDE_CHANGE for c in chosen])),
            "lost": float(np.mean([c["lost"] for c in chosen])),
            "distance": float(np.median([c["distance"] for c in chosen]))}
