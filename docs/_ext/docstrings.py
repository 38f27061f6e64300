"""A Sphinx extension: the docstrings' bars (``|G|``, ``||v||``) read as
text, and their aligned plain-text tables (a name,
then its description in a column, continued on the lines below) shown as
they read in the source, as preformatted blocks, rather than reparsed as
reStructuredText definition lists.

A paragraph is such a table when it does not open a list and one of its
lines is indented further than its first by more than two columns (a list
item's continuation is indented by two)."""

from __future__ import annotations


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip())


def is_table(paragraph: list[str]) -> bool:
    first = paragraph[0].lstrip()
    if first.startswith(("* ", "- ", "..", ":")) or paragraph[0].rstrip().endswith("::"):
        return False
    base = _indent(paragraph[0])
    return len(paragraph) > 1 and any(_indent(line) > base + 2 for line in paragraph[1:])


def _bars(line: str) -> str:
    """A line of prose with its ``|`` (absolute values, norms) escaped, so
    reStructuredText reads no substitution; inline literals kept."""
    parts = line.split("``")
    return "``".join(part if k % 2 else part.replace("|", "\\|") for k, part in enumerate(parts))


def preformat(lines: list[str]) -> list[str]:
    """``lines`` with each table paragraph turned into a literal block (a
    paragraph after a line ending in ``::`` is one already)."""
    out, paragraph = [], []

    def flush():
        before = next((line for line in reversed(out) if line.strip()), "")
        if paragraph and not before.rstrip().endswith("::") and is_table(paragraph):
            base = " " * _indent(paragraph[0])
            out.extend([base + "::", ""] + ["    " + line for line in paragraph])
        elif before.rstrip().endswith("::"):
            out.extend(paragraph)
        else:
            out.extend(_bars(line) for line in paragraph)
        paragraph.clear()

    for line in lines:
        if line.strip():
            paragraph.append(line)
        else:
            flush()
            out.append(line)
    flush()
    return out


def process(app, what, name, obj, options, lines) -> None:
    lines[:] = preformat(lines)


def skip(app, what, name, obj, skip, options):
    """Leave out what scikit-learn gives its estimators' subclasses (the
    ``set_*_request`` methods of metadata routing): not this project's API."""
    if "_metadata_requests" in getattr(obj, "__qualname__", "") + getattr(obj, "__module__", ""):
        return True
    return None


def setup(app):
    app.connect("autodoc-process-docstring", process)
    app.connect("autodoc-skip-member", skip)
    return {"parallel_read_safe": True}
