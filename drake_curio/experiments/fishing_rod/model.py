"""The fishing arm's model (models/fishing_rod/fishing_rod.urdf), written
by ``python -m drake_curio.experiments.fishing_rod.model`` from the
dimensions below; a test checks the file equals what this writes.

Seed 003 Sec. IV-A gives "a simulated 6 degrees-of-freedom robotic arm
holding a fishing rod" with "a flexible line" and no dimensions; these are
ours.  Frames: x forward over the water, z up; the arm's base is welded
0.5 m above the water (the plane z = 0) by the scene's directives.

arm     joint1 yaw (z) at the base, a 5 cm turret; joint2 shoulder pitch (y)
        and the 30 cm upper arm; joint3 elbow pitch (y) and the 30 cm
        forearm; joint4 forearm roll (x) and a 4 cm wrist; joint5 wrist
        pitch (y) and a 4 cm hand; joint6 the rod's yaw (z) in the hand.
        Cylinders of 1.0, 0.8, 0.5, 0.1 and 0.1 kg.
rod     rigid, 1 m along the hand's x, 0.15 kg.
line    ``LINE_LINKS`` rigid segments of ``LINE_LENGTH / LINE_LINKS``, each
        on a passive universal joint (two perpendicular revolute axes, no
        twist, which a line does not resist) with viscous damping
        ``LINE_DAMPING``, the first at the rod's tip; a hook of
        ``HOOK_MASS`` welded to the last segment's end.  Eight links: the
        line bends in a wave along its length (a mode shape needs several
        links per half wave) while one cast stays fast to simulate (a plant
        step grows with the number of joints; benchmarks/fishing_rod.py).

No collision geometry: nothing in the world touches anything; the water is
only where the hook's height crosses zero (the world detects it).
"""

from __future__ import annotations

from pathlib import Path

LINE_LENGTH = 0.6
LINE_LINKS = 8
LINE_LINK_MASS = 0.003
LINE_DAMPING = 5e-3
"""N m s / rad per universal-joint axis."""
HOOK_MASS = 0.015
ROD_LENGTH = 1.0

ARM = (
    # joint, axis, parent, link, length along x, mass, radius, colour
    ("joint1", "0 0 1", "base", "turret", 0.05, 1.0, 0.05, "0.3 0.3 0.35 1"),
    ("joint2", "0 1 0", "turret", "upper_arm", 0.30, 0.8, 0.03, "0.2 0.4 0.8 1"),
    ("joint3", "0 1 0", "upper_arm", "forearm", 0.30, 0.5, 0.025, "0.2 0.5 0.85 1"),
    ("joint4", "1 0 0", "forearm", "wrist", 0.04, 0.1, 0.02, "0.3 0.3 0.35 1"),
    ("joint5", "0 1 0", "wrist", "hand", 0.04, 0.1, 0.02, "0.3 0.3 0.35 1"),
    ("joint6", "0 0 1", "hand", "rod", ROD_LENGTH, 0.15, 0.008, "0.55 0.35 0.15 1"),
)
JOINT_LIMIT = 3.0
"""The model's joint limits (rad), beyond every joint's policy range."""
MODEL = Path("fishing_rod") / "fishing_rod.urdf"


def _cylinder_inertia(mass: float, length: float, radius: float) -> str:
    axial, transverse = mass * radius**2 / 2, mass * (3 * radius**2 + length**2) / 12
    return f'<inertia ixx="{axial:.6e}" ixy="0" ixz="0" iyy="{transverse:.6e}" iyz="0" izz="{transverse:.6e}"/>'


def _link_along_x(name, length, mass, radius, colour) -> str:
    return (f'  <link name="{name}">\n'
            f'    <inertial><origin xyz="{length / 2:.6f} 0 0"/><mass value="{mass}"/>'
            f'{_cylinder_inertia(mass, length, radius)}</inertial>\n'
            f'    <visual><origin xyz="{length / 2:.6f} 0 0" rpy="0 1.5707963268 0"/>'
            f'<geometry><cylinder radius="{radius}" length="{length}"/></geometry>'
            f'<material name="{name}_colour"><color rgba="{colour}"/></material></visual>\n'
            f'  </link>')


def urdf() -> str:
    """The model file's text."""
    lines = ['<?xml version="1.0"?>',
             "<!-- Written by python -m drake_curio.experiments.fishing_rod.model; its docstring gives the dimensions. -->",
             '<robot name="fishing_rod" xmlns:drake="http://drake.mit.edu">',
             '  <link name="base"/>']
    offset = "0 0 0"
    for joint, axis, parent, link, length, mass, radius, colour in ARM:
        lines.append(_link_along_x(link, length, mass, radius, colour))
        lines.append(f'  <joint name="{joint}" type="revolute"><parent link="{parent}"/><child link="{link}"/>'
                     f'<origin xyz="{offset}"/><axis xyz="{axis}"/>'
                     f'<limit lower="{-JOINT_LIMIT}" upper="{JOINT_LIMIT}" effort="1000" velocity="100"/></joint>')
        offset = f"{length} 0 0" if link != "turret" else f"0 0 {length}"
    segment = LINE_LENGTH / LINE_LINKS
    transverse = LINE_LINK_MASS * segment**2 / 12
    parent = "rod"
    for k in range(LINE_LINKS):
        name = f"line{k}"
        lines.append(f'  <link name="{name}">\n'
                     f'    <inertial><origin xyz="0 0 {-segment / 2:.6f}"/><mass value="{LINE_LINK_MASS}"/>'
                     f'<inertia ixx="{transverse:.6e}" ixy="0" ixz="0" iyy="{transverse:.6e}" iyz="0" izz="1e-10"/></inertial>\n'
                     f'    <visual><origin xyz="0 0 {-segment / 2:.6f}"/>'
                     f'<geometry><cylinder radius="0.002" length="{segment:.6f}"/></geometry>'
                     '<material name="line_colour"><color rgba="0.92 0.92 0.85 1"/></material></visual>\n'
                     f'  </link>')
        lines.append(f'  <drake:joint name="line_joint{k}" type="universal"><parent link="{parent}"/><child link="{name}"/>'
                     f'<origin xyz="{offset}"/><dynamics damping="{LINE_DAMPING}"/></drake:joint>')
        parent, offset = name, f"0 0 {-segment:.6f}"
    lines.append(f'  <link name="hook">\n    <inertial><mass value="{HOOK_MASS}"/>'
                 f'<inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial>\n'
                 '    <visual><geometry><sphere radius="0.015"/></geometry>'
                 '<material name="hook_colour"><color rgba="0.85 0.1 0.1 1"/></material></visual>\n  </link>')
    lines.append(f'  <joint name="hook_weld" type="fixed"><parent link="{parent}"/><child link="hook"/>'
                 f'<origin xyz="{offset}"/></joint>')
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


def model_path() -> Path:
    from drake_curio.scenes.packages import models_dir

    return models_dir() / MODEL


if __name__ == "__main__":
    from drake_curio.atomic import write_atomic

    write_atomic(model_path(), urdf())
    print(model_path())
