"""World events applied by the episode driver (systems/world_events.py)."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from drake_curio.scenes.station import build_station
from drake_curio.systems.world_events import run_episodes, set_positions


def test_events_change_the_world_at_their_time_in_every_episode():
    """The planar arm held at zero by its PD; 0.3 s into each 0.5 s episode an
    event throws it to (0.8, 0, 0): just after, it is there; by the period's
    end the PD has pulled it most of the way back."""
    station = build_station("planar-arm")
    plant = station.plant
    simulator = Simulator(station.diagram)
    context = simulator.get_mutable_context()
    station.diagram.GetInputPort("arm.desired_state").FixValue(context, np.zeros(6))
    seen, ends = [], []

    def thrown(root, episode):
        set_positions(plant, [0.8, 0.0, 0.0])(root, episode)
        seen.append((episode, root.get_time()))

    def at_the_end(root, episode):
        ends.append(plant.GetPositions(plant.GetMyContextFromRoot(root))[0])

    run_episodes(simulator, 0.5, 3, [thrown], at=0.3, after_each=at_the_end)
    assert [e for e, _ in seen] == [0, 1, 2]
    np.testing.assert_allclose([t for _, t in seen], [0.3, 0.8, 1.3])
    assert len(ends) == 3 and all(0 < q < 0.4 for q in ends)  # pulled back from 0.8 towards 0
    run_episodes(simulator, 0.5, 1, [], at=0.0, after_each=at_the_end)  # continues at the next period
    assert simulator.get_context().get_time() == pytest.approx(2.0)
    with pytest.raises(ValueError, match="0 <= at < period"):
        run_episodes(simulator, 0.5, 1, [], at=0.5)
