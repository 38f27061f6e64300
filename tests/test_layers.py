"""The layering of docs/architecture.md, checked on the source."""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "drake_curio"


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def test_learning_never_imports_pydrake():
    files = list((PACKAGE / "learning").rglob("*.py"))
    assert files
    offenders = [str(f) for f in files if any(n.split(".")[0] == "pydrake" for n in _imports(f))]
    assert offenders == []


def test_scenes_know_nothing_of_learning():
    offenders = [
        str(f) for f in (PACKAGE / "scenes").rglob("*.py")
        if any(n.startswith(("drake_curio.learning", "drake_curio.experiments")) for n in _imports(f))
    ]
    assert offenders == []


def test_the_atomic_writer_stands_below_every_layer():
    assert not any(n.startswith("drake_curio") for n in _imports(PACKAGE / "atomic.py"))
    scenes = [n for f in (PACKAGE / "scenes").rglob("*.py") for n in _imports(f)]
    assert not any(n.startswith("drake_curio.runner") for n in scenes)
