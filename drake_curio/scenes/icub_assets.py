"""Make the ``icub-models`` iCub loadable by Drake, once, in a cache folder.

The package ships URDFs whose meshes are STL, which Drake's parser refuses.
:func:`prepare_icub` writes, outside the repository (the meshes are
CC-BY-SA and are never committed):

``<cache>/iCub/meshes/...obj``      each referenced STL converted to OBJ
``<cache>/iCub/robots/<model>/model.urdf``  the URDF with

* mesh file names pointing at the OBJ files,
* Gazebo plugins and sensor tags removed (Drake ignores them with warnings),
* collision geometry kept only on the links that touch objects (forearms and
  hands, see :data:`CONTACT_LINKS`); Drake uses the convex hull of a mesh for
  point contact, which is the simplification the scenes rely on.

The cache folder is ``$DRAKE_CURIO_CACHE`` or ``~/.cache/drake_curio``.  The
work is done once per model; a stamp file records the source URDF's size and
modification time and the converter's version so a changed package is
converted again.  No network is used.
"""

from __future__ import annotations

import json
import os
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from drake_curio.scenes.stl import stl_to_obj

ICUB_MODEL = "iCubGazeboV2_7"
"""The default iCub model (the newest v2 model in ``icub-models``)."""

CONTACT_LINKS = frozenset({"r_forearm", "r_hand", "l_forearm", "l_hand"})
"""Links whose collision geometry is kept (their convex hulls)."""

_CONVERTER_VERSION = 2
_PACKAGE = "iCub"


def cache_root() -> Path:
    return Path(os.environ.get("DRAKE_CURIO_CACHE", Path.home() / ".cache" / "drake_curio"))


def icub_source_root() -> Path:
    """The ``share/iCub`` folder installed by the ``icub-models`` wheel."""
    import icub_models

    return Path(icub_models.get_models_path()).parent


def available_models() -> list[str]:
    import icub_models

    return sorted(name for name in icub_models.get_robot_names() if name.startswith("iCub"))


def prepare_icub(model: str = ICUB_MODEL, cache: Path | None = None) -> Path:
    """Convert ``model`` if needed and return the package root for ``package://iCub``."""
    if model not in available_models():
        raise ValueError(f"unknown iCub model {model!r}; icub-models has: {', '.join(available_models())}")
    source_root = icub_source_root()
    source_urdf = source_root / "robots" / model / "model.urdf"
    package_root = (cache or cache_root()) / _PACKAGE
    target_urdf = package_root / "robots" / model / "model.urdf"
    stamp_path = target_urdf.with_name("stamp.json")
    stat = source_urdf.stat()
    stamp = {"source": str(source_urdf), "size": stat.st_size, "mtime": stat.st_mtime,
             "converter": _CONVERTER_VERSION}
    if target_urdf.exists() and stamp_path.exists():
        try:
            if json.loads(stamp_path.read_text()) == stamp:
                return package_root
        except json.JSONDecodeError:
            pass
    tree = ET.parse(source_urdf)
    robot = tree.getroot()
    for child in list(robot):
        if child.tag in ("gazebo", "sensor"):
            robot.remove(child)
    for link in robot.iter("link"):
        if link.get("name") not in CONTACT_LINKS:
            for collision in link.findall("collision"):
                link.remove(collision)
    prefix = f"package://{_PACKAGE}/"
    for mesh in robot.iter("mesh"):
        name = mesh.get("filename", "")
        if not name.startswith(prefix) or not name.lower().endswith(".stl"):
            continue
        relative = name[len(prefix):]
        obj_relative = relative[: -len(".stl")] + ".obj"
        obj_path = package_root / obj_relative
        stl_to_obj(source_root / relative, obj_path)
        mesh.set("filename", prefix + obj_relative)
    target_urdf.parent.mkdir(parents=True, exist_ok=True)
    _atomic_write(target_urdf, ET.tostring(robot, encoding="unicode"))
    _atomic_write(stamp_path, json.dumps(stamp))
    return package_root


def _atomic_write(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
    with os.fdopen(fd, "w") as handle:
        handle.write(text)
    os.replace(tmp, path)
