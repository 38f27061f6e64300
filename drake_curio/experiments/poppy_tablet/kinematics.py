"""Forward kinematics of the stylus tip for many joint samples at once: the
kinematic mode's hot path.

:class:`TipKinematics` reads the chain from the world to the tip's body off a
MultibodyPlant once (each joint's fixed frames and, for a revolute joint, its
axis; a weld's fixed pose) and then composes the chain with numpy for N
samples together: for every joint on the path, X_PC(q) = X_PF R_F(axis, q)
X_MC (Drake's joint convention: F on the parent, M on the child).  It equals
the plant's own ``EvalBodyPoseInWorld`` to 1e-12 m (tested), about fifty
times faster per sample than one plant evaluation per sample.
"""

from __future__ import annotations

import numpy as np


def _rotations(axis: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """Rotation matrices (N, 3, 3) about the unit ``axis`` by ``angles`` (Rodrigues)."""
    x, y, z = axis
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    c, s = np.cos(angles)[:, None, None], np.sin(angles)[:, None, None]
    return np.eye(3) + s * k + (1.0 - c) * (k @ k)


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
        self._constants, self._axes, self._columns = [], [], []
        R, p = np.eye(3), np.zeros(3)
        for kind, k, R_PF, p_PF, axis, R_MC, p_MC in links:
            p, R = p + R @ p_PF, R @ R_PF
            if kind == "revolute":
                self._constants.append((R, p))
                self._axes.append(axis)
                self._columns.append(k)
                R, p = R_MC, p_MC
        self._constants.append((R, p + R @ self.p_BT))  # the last one ends at the tip point

    def tips(self, q) -> np.ndarray:
        """Tip positions in the world (N, 3) for joint positions q (N, J)."""
        q = np.atleast_2d(np.asarray(q, dtype=float))
        R0, p0 = self._constants[0]
        rotation = np.broadcast_to(R0, (len(q), 3, 3))
        position = np.broadcast_to(p0, (len(q), 3))
        for (R_c, p_c), axis, k in zip(self._constants[1:], self._axes, self._columns):
            rotation = rotation @ _rotations(axis, q[:, k])
            position = position + rotation @ p_c
            rotation = rotation @ R_c
        return position
