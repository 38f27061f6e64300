"""Self-contained HTML pages (the report's and the gallery's): one style and
the pieces they share.  Images are embedded as data URIs, so a page opens
with no network and no file beside it; links to run directories and
replays are relative to the page."""

from __future__ import annotations

import base64
import html
import os
import re
from pathlib import Path

STYLE = """
:root { --ink: #1d2330; --faint: #5b6475; --rule: #d8dce4; --band: #f4f6f9; --accent: #2f5fa7; }
* { box-sizing: border-box; }
body { font: 15px/1.5 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif; color: var(--ink);
       max-width: 1080px; margin: 0 auto; padding: 24px 28px 64px; }
h1 { font-size: 1.6em; margin: 0 0 4px; }
h2 { font-size: 1.2em; margin: 36px 0 8px; padding-bottom: 4px; border-bottom: 1px solid var(--rule); }
h3 { font-size: 1.02em; margin: 20px 0 6px; }
p.lead { color: var(--faint); margin: 0 0 16px; }
a { color: var(--accent); }
code, pre { font: 13px/1.45 ui-monospace, "DejaVu Sans Mono", monospace; background: var(--band); }
code { padding: 1px 4px; border-radius: 3px; }
pre { padding: 10px 12px; border-radius: 4px; overflow-x: auto; white-space: pre-wrap; }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 4px 18px; margin: 12px 0;
           padding: 12px 16px; background: var(--band); border-radius: 6px; }
dl.facts dt { font-weight: 600; color: var(--faint); }
dl.facts dd { margin: 0; }
table { border-collapse: collapse; margin: 8px 0 4px; font-size: 14px; }
th, td { padding: 4px 10px; border-bottom: 1px solid var(--rule); text-align: left; vertical-align: top; }
th { background: var(--band); font-weight: 600; }
div.wide { overflow-x: auto; }
td.number { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
p.note { color: var(--faint); font-size: 13px; margin: 4px 0 0; }
figure { margin: 18px 0 28px; }
figure img { max-width: 100%; border: 1px solid var(--rule); border-radius: 4px; }
figcaption { color: var(--faint); font-size: 14px; max-width: 820px; margin-top: 6px; }
figcaption b { color: var(--ink); }
.cards { display: grid; grid-template-columns: repeat(auto-fill, minmax(320px, 1fr)); gap: 20px; }
.card { border: 1px solid var(--rule); border-radius: 8px; padding: 14px 16px; }
.card img { width: 100%; border-radius: 4px; }
"""


NUMBER = re.compile(r"^-?\d")


def esc(value) -> str:
    return html.escape(str(value))


def document(title: str, body: str) -> str:
    """A whole page: ``body`` (HTML) under ``title``, with the shared style."""
    return (f"<!doctype html>\n<html lang='en'><head><meta charset='utf-8'>"
            f"<meta name='viewport' content='width=device-width, initial-scale=1'>"
            f"<title>{esc(title)}</title><style>{STYLE}</style></head>\n<body>\n{body}\n</body></html>\n")


def facts(pairs) -> str:
    """A definition list of (term, HTML value) pairs."""
    return "<dl class='facts'>" + "".join(f"<dt>{esc(k)}</dt><dd>{v}</dd>" for k, v in pairs) + "</dl>"


def table(rows: list[dict], note: str = "") -> str:
    """Rows of equal keys as a table; cells that read as numbers are set right."""
    if not rows:
        return ""
    head = "".join(f"<th>{esc(k)}</th>" for k in rows[0])
    body = "".join("<tr>" + "".join(_cell(v) for v in row.values()) + "</tr>" for row in rows)
    return (f"<div class='wide'><table><tr>{head}</tr>{body}</table></div>"
            + (f"<p class='note'>{note}</p>" if note else ""))


class Html(str):
    """Text that is HTML already (a link): a table cell keeps it as it is."""


def _cell(value) -> str:
    if isinstance(value, Html):
        return f"<td>{value}</td>"
    text = str(value)
    return f"<td class='number'>{esc(text)}</td>" if NUMBER.match(text) else f"<td>{esc(text)}</td>"


def png_uri(path: Path) -> str:
    return "data:image/png;base64," + base64.b64encode(Path(path).read_bytes()).decode()


def figure(path: Path, title: str, caption: str, anchor: str = "") -> str:
    """An embedded PNG with its title and caption (both HTML-escaped)."""
    name = f" id='{esc(anchor)}'" if anchor else ""
    return (f"<figure{name}><img src='{png_uri(path)}' alt='{esc(title)}'>"
            f"<figcaption><b>{esc(title)}.</b> {esc(caption)}</figcaption></figure>")


def link(target: Path, page: Path, text: str) -> Html:
    """A link from the page at ``page`` to ``target`` (relative, so the two move together)."""
    href = os.path.relpath(Path(target).resolve(), Path(page).resolve().parent)
    return Html(f"<a href='{esc(Path(href).as_posix())}'>{esc(text)}</a>")
