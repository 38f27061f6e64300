"""Forward kinematics of the stylus tip for many joint samples at once: the
kinematic mode's hot path.

:class:`TipKinematics` reads the chain from the world to the tip's body off a
MultibodyPlant once (each joint's fixed frames and, for a revolute joint, its
axis; a weld's fixed pose) and then evaluates the chain with numpy for N
samples together: for every joint on the path, X_PC(q) = X_PF R_F(axis, q)
X_MC (Drake's joint convention: F on the parent, M on the child).  It equals
the plant's own ``EvalBodyPoseInWorld`` to 1e-12 m (tested); with it the
kinematic mode runs about 2000 episodes/s (benchmarks/poppy_tablet.py).
"""

from __future__ import annotations

import numpy as np


class TipKinematics:
    """Tip positions in the world for joint positions of the ``joints`` (names,
    in the order of the columns of q)."""

    def __init__(self, plant, joints: list[str], tip_frame: str, model_instance=None):
        context = plant.CreateDefaultContext()
        tip = plant.GetFrameByName(tip_frame)
        self.p_BT = tip.GetFixedPoseInBodyFrame().translation()
        inboard = {}
        for index in plant.GetJointIndices():
            joint = plant.get_joint(index)
            inboard[int(joint.child_body().index())] = joint
        column = {name: k for k, name in enumerate(joints)}
        world = int(plant.world_body().index())
        links, body = [], tip.body()
        while int(body.index()) != world:
            joint = inboard[int(body.index())]
            parent = joint.parent_body()
            if joint.name() in column and joint.type_name() == "revolute":
                X_PF = joint.frame_on_parent().GetFixedPoseInBodyFrame()
                X_MC = joint.frame_on_child().GetFixedPoseInBodyFrame().inverse()
                axis = np.asarray(plant.GetJointByName(joint.name(), joint.model_instance()).revolute_axis(), dtype=float)
                links.append(("revolute", column[joint.name()], X_PF.rotation().matrix(), X_PF.translation(),
                              axis, X_MC.rotation().matrix(), X_MC.translation()))
            elif joint.num_positions() == 0:  # a weld: its pose is fixed
                X_PC = plant.EvalBodyPoseInWorld(context, parent).inverse() @ plant.EvalBodyPoseInWorld(context, body)
                links.append(("fixed", None, X_PC.rotation().matrix(), X_PC.translation(), None, None, None))
            else:
                raise ValueError(f"TipKinematics: joint {joint.name()!r} ({joint.type_name()}) on the tip's path "
                                 f"is neither a weld nor one of {joints}")
            body = parent
        links = links[::-1]  # from the world outwards
        missing = sorted(set(joints) - {joints[link[1]] for link in links if link[0] == "revolute"})
        if missing:
            raise ValueError(f"TipKinematics: joints {missing} are not on the path to {tip_frame!r}")
        # Merged: X_WT = C_0 R(q_a) C_1 R(q_b) ... C_n, each C_i a constant
        # transform (the fixed frames and welds between two joints).
        self._constants, self._axis_maps, self._columns = [], [], []
        R, p = np.eye(3), np.zeros(3)
        for kind, k, R_PF, p_PF, axis, R_MC, p_MC in links:
            p, R = p + R @ p_PF, R @ R_PF
            if kind == "revolute":
                self._constants.append((R, p))
                x, y, z = axis  # a x p = p @ cross_T; (a . p) a = p @ along
                self._axis_maps.append((np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]]).T, np.outer(axis, axis)))
                self._columns.append(k)
                R, p = R_MC, p_MC
        self._constants.append((R, p + R @ self.p_BT))  # the last one ends at the tip point

    def tips(self, q) -> np.ndarray:
        """Tip positions in the world (N, 3) for joint positions q (N, J).

        The tip point is carried inwards, from the last constant to the
        world: p <- R_c p + p_c for each constant transform and, for each
        joint, Rodrigues' rotation of a vector, p <- cos q p + sin q (a x p)
        + (1 - cos q)(a . p) a; only (N, 3) arrays and constant 3 x 3
        products, no N-fold matrix products."""
        q = np.atleast_2d(np.asarray(q, dtype=float))
        point = np.broadcast_to(self._constants[-1][1], (len(q), 3))
        for (R_c, p_c), (cross_T, along), k in zip(self._constants[-2::-1], self._axis_maps[::-1], self._columns[::-1]):
            c, s = np.cos(q[:, k])[:, None], np.sin(q[:, k])[:, None]
            point = c * point + s * (point @ cross_T) + (1.0 - c) * (point @ along)
            point = point @ R_c.T + p_c
        return point
