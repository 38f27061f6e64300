"""What every diagram script shares: arguments, Graphviz output, Meshcat."""

from __future__ import annotations

import argparse
import shutil
import subprocess
import time
from pathlib import Path

from pydrake.systems.framework import Diagram


def arguments(description: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--out", type=Path, default=Path("out/diagrams"), help="folder for the .dot/.svg files")
    parser.add_argument("--meshcat", action="store_true", help="open Meshcat and simulate 5 s at home")
    return parser.parse_args()


def write_graphviz(diagram: Diagram, out: Path, name: str, max_depth: int = 2) -> Path:
    """Write ``name.dot`` and, where Graphviz's ``dot`` exists, ``name.svg``."""
    out.mkdir(parents=True, exist_ok=True)
    dot = out / f"{name}.dot"
    dot.write_text(diagram.GetGraphvizString(max_depth=max_depth))
    if shutil.which("dot"):
        svg = dot.with_suffix(".svg")
        subprocess.run(["dot", "-Tsvg", str(dot), "-o", str(svg)], check=True)
        return svg
    return dot


def show(scene: str, seconds: float = 5.0) -> None:
    from drake_curio.scenes.viewing import view

    held = view(scene, seconds)
    print(f"Meshcat: {held.visualizer_meshcat.web_url()} (Ctrl-C to quit)")
    try:
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        pass


def main(scene: str) -> None:
    """Build ``scene``'s station held at home, write its Graphviz picture, and
    with ``--meshcat`` show it."""
    from drake_curio.scenes.viewing import hold_home

    args = arguments(f"Draw the {scene} station Diagram; optionally open Meshcat.")
    print(write_graphviz(hold_home(scene).diagram, args.out, scene))
    if args.meshcat:
        show(scene)
