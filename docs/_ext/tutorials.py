"""A Sphinx extension: the tutorials (``tutorials/*.py``, ``# %%`` cells)
executed cell by cell and written as Markdown pages with their outputs.

Each tutorial runs in a process of its own (``python tutorials.py run
TUTORIAL OUT``), its code cells one after the other in one namespace, with
``DRAKE_CURIO_OUT`` set to a folder of its own: what a cell prints is shown
under it, the PNG pictures a cell writes there are shown after it, and the
pages it writes (Meshcat replays, reports) are linked.  A
page is made again only when its tutorial is newer than it.  A tutorial
that fails fails the build."""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil
import subprocess
import sys
import traceback
from pathlib import Path

DOCS = Path(__file__).resolve().parents[1]
ROOT = DOCS.parent
PAGES = DOCS / "_generated" / "tutorials"


def cells(source: str) -> list[tuple[str, str]]:
    """The (kind, text) cells of a ``# %%`` script: kind "markdown" (the
    comment marks stripped) or "code"."""
    found, kind, lines = [], None, []

    def close():
        text = "\n".join(lines).strip("\n")
        if kind is not None and text.strip():
            found.append((kind, text))

    for line in source.splitlines():
        if line.startswith("# %%"):
            close()
            kind, lines = ("markdown" if "[markdown]" in line else "code"), []
        elif kind == "markdown":
            lines.append(line[2:] if line.startswith("# ") else line.lstrip("#"))
        elif kind is not None:
            lines.append(line)
    close()
    return found


def run(tutorial: Path, out: Path) -> None:
    """Execute ``tutorial``'s code cells in one namespace; write
    ``out/cells.json``: per cell its printed text and the new pictures."""
    out.mkdir(parents=True, exist_ok=True)
    pictures = out / "out"
    os.environ["DRAKE_CURIO_OUT"] = str(pictures)
    os.chdir(ROOT)
    namespace = {"__name__": "__main__", "__file__": str(tutorial)}
    results, seen = [], set()
    for kind, text in cells(tutorial.read_text()):
        if kind != "code":
            continue
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            try:
                exec(compile(text, str(tutorial), "exec"), namespace)
            except Exception:
                traceback.print_exc(file=sys.stderr)
                sys.exit(1)
        made = [p for p in pictures.rglob("*") if p.suffix in (".png", ".html") and p not in seen]
        seen.update(made)
        new = sorted(p for p in made if p.suffix == ".png" and not p.name.endswith("_depth.png"))
        pages = sorted(p for p in made if p.suffix == ".html")
        results.append({"printed": printed.getvalue(), "pictures": [str(p.relative_to(out)) for p in new],
                        "pages": [str(p.relative_to(out)) for p in pages]})
    (out / "cells.json").write_text(json.dumps(results))


def page(tutorial: Path, out: Path) -> str:
    """The Markdown page of an executed tutorial."""
    results = iter(json.loads((out / "cells.json").read_text()))
    parts = []
    for kind, text in cells(tutorial.read_text()):
        if kind == "markdown":
            parts.append(text)
            continue
        parts.append(f"```python\n{text}\n```")
        result = next(results)
        if result["printed"].strip():
            parts.append(f"```text\n{result['printed'].rstrip()}\n```")
        parts += [f"![{Path(p).stem}]({tutorial.stem}/{p})" for p in result["pictures"]]
        if result["pages"]:  # Meshcat replays and reports: downloads of the built site
            parts.append("Written: " + ", ".join(f"[{Path(p).name}]({tutorial.stem}/{p})" for p in result["pages"]))
    source = os.path.relpath(tutorial, PAGES)
    parts.append(f"*The script: [`tutorials/{tutorial.name}`]({source}); run it with `python tutorials/{tutorial.name}`.*")
    return "\n\n".join(parts) + "\n"


def render(app) -> None:
    """Execute every tutorial newer than its page and write the pages."""
    PAGES.mkdir(parents=True, exist_ok=True)
    tutorials = sorted((ROOT / "tutorials").glob("[0-9]*.py"))
    for tutorial in tutorials:
        target, out = PAGES / f"{tutorial.stem}.md", PAGES / tutorial.stem
        if target.exists() and target.stat().st_mtime >= tutorial.stat().st_mtime:
            continue
        shutil.rmtree(out, ignore_errors=True)
        print(f"tutorials: executing {tutorial.name}", flush=True)
        subprocess.run([sys.executable, __file__, "run", str(tutorial), str(out)], check=True)
        target.write_text(page(tutorial, out))
    index = ["# Tutorials", "", "Each tutorial is a script of `# %%` cells; here each is executed, with what it "
             "prints and the pictures it makes under its cells.", "", "```{toctree}", ":maxdepth: 1", ""]
    index += [t.stem for t in tutorials] + ["```", ""]
    (PAGES / "index.md").write_text("\n".join(index))


def setup(app):
    app.connect("builder-inited", render)
    return {"parallel_read_safe": True}


if __name__ == "__main__" and sys.argv[1:2] == ["run"]:
    run(Path(sys.argv[2]).resolve(), Path(sys.argv[3]).resolve())
