"""The Task-Relevant Roadmap (seed 002 Sec. 6) grown with InverseKinematics."""

import numpy as np
import pytest

from drake_curio.experiments.icub_cup.roadmap import (
    TOLERANCE, Roadmap, RoadmapSpec, build_roadmap, load_roadmap, solve_order, violations)
from drake_curio.scenes.icub_body import UPPER_BODY_JOINTS, upper_body_world


@pytest.fixture(scope="module")
def world():
    return upper_body_world()


def adjacent_steps(poses: np.ndarray) -> np.ndarray:
    across = np.linalg.norm(np.diff(poses, axis=0), axis=-1).ravel()
    away = np.linalg.norm(np.diff(poses, axis=1), axis=-1).ravel()
    return np.r_[across, away]


def test_every_stored_node_meets_its_constraints_by_forward_kinematics(world):
    roadmap = load_roadmap()
    assert roadmap.poses.shape == (10, 5, len(UPPER_BODY_JOINTS))
    np.testing.assert_allclose(roadmap.positions, roadmap.spec.nodes())
    for node in np.ndindex(10, 5):
        broken = {k: v for k, v in violations(world, roadmap.spec, roadmap.poses[node], roadmap.positions[node]).items()
                  if v > TOLERANCE}
        assert not broken, (node, broken)


def test_the_checks_see_a_broken_pose(world):
    """A stored pose moved to the neighbouring node's target, and one with
    the shoulder turned: the forward-kinematics check names what breaks."""
    roadmap = load_roadmap()
    assert violations(world, roadmap.spec, roadmap.poses[3, 2], roadmap.positions[4, 2])["hand position"] > 0.04
    twisted = roadmap.poses[3, 2].copy()
    twisted[UPPER_BODY_JOINTS.index("r_shoulder_yaw")] += 0.5
    broken = violations(world, roadmap.spec, twisted, roadmap.positions[3, 2])
    assert broken["hand position"] > 0.01 and broken["palm tilt"] > 0


def test_adjacent_nodes_are_short_joint_space_moves():
    """A step to a neighbouring node moves the 20 joints by far less than a
    jump between two random nodes of the grid."""
    poses = load_roadmap().poses
    steps = adjacent_steps(poses)
    flat = poses.reshape(-1, poses.shape[-1])
    rng = np.random.default_rng(0)
    pairs = rng.integers(0, len(flat), size=(500, 2))
    jumps = np.linalg.norm(flat[pairs[:, 0]] - flat[pairs[:, 1]], axis=1)
    assert steps.max() < 0.6 and np.median(steps) < 0.5 * np.median(jumps[jumps > 0])


def test_the_build_is_deterministic_and_solves_every_node(world):
    first, second = build_roadmap(world=world), build_roadmap(world=world)
    np.testing.assert_array_equal(first.poses, second.poses)
    assert not np.isnan(first.poses).any() and first.solver in ("SNOPT", "IPOPT")


def test_solve_order_covers_the_grid_from_its_start_through_neighbours():
    spec = RoadmapSpec()
    order = solve_order(spec, (4, 2))
    assert len(order) == 50 and len(set(order)) == 50 and order[0] == (4, 2)
    for k, node in enumerate(order[1:], 1):  # each node has a solved neighbour when its turn comes
        assert any(abs(node[0] - a) + abs(node[1] - b) == 1 for a, b in order[:k])


def test_a_roadmap_file_of_another_grid_is_refused():
    data = load_roadmap().to_json()
    data["poses"] = data["poses"][:9]
    with pytest.raises(ValueError, match="do not fit a 10 x 5 grid"):
        Roadmap.from_json(data)
    with pytest.raises(ValueError, match="schema"):
        Roadmap.from_json({**data, "schema": "other"})


def test_trm_build_writes_a_roadmap_that_loads_and_holds(tmp_path, capsys, world):
    from drake_curio.cli import main

    out = tmp_path / "roadmap.json"
    assert main(["trm", "build", "--out", str(out)]) == 0
    assert "10 x 5 nodes solved" in capsys.readouterr().out
    roadmap = load_roadmap(out)
    for node in ((0, 0), (9, 4), (4, 2)):
        assert max(violations(world, roadmap.spec, roadmap.poses[node], roadmap.positions[node]).values()) <= TOLERANCE
