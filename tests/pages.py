"""Reading a generated HTML page as a browser would need it: its text, and
every image and link it references, each checked to exist."""

from __future__ import annotations

import base64
import dataclasses as dc
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlparse

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@dc.dataclass
class Page:
    text: str
    """The visible text, whitespace collapsed."""
    images: list[bytes]
    """Every <img>'s PNG bytes."""
    links: list[Path]
    """Every local <a href> target."""
    captions: list[str]


class _Reader(HTMLParser):
    def __init__(self):
        super().__init__()
        self.text, self.images, self.hrefs, self.captions = [], [], [], []
        self._skip, self._caption = 0, None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag in ("style", "script"):
            self._skip += 1
        elif tag == "img":
            self.images.append(attrs.get("src", ""))
        elif tag == "a" and attrs.get("href"):
            self.hrefs.append(attrs["href"])
        elif tag == "figcaption":
            self._caption = []

    def handle_endtag(self, tag):
        if tag in ("style", "script"):
            self._skip -= 1
        elif tag == "figcaption" and self._caption is not None:
            self.captions.append(" ".join("".join(self._caption).split()))
            self._caption = None

    def handle_data(self, data):
        if not self._skip:
            self.text.append(data)
            if self._caption is not None:
                self._caption.append(data)


def read_page(path: Path) -> Page:
    """The page at ``path``; an AssertionError naming any image that is not a
    PNG (embedded or beside the page) or any local link whose target is missing."""
    path = Path(path)
    reader = _Reader()
    reader.feed(path.read_text(encoding="utf-8"))
    images = []
    for src in reader.images:
        if src.startswith("data:image/png;base64,"):
            data = base64.b64decode(src.split(",", 1)[1], validate=True)
        else:
            target = path.parent / unquote(urlparse(src).path)
            assert target.is_file(), f"{path}: the image {src} does not exist"
            data = target.read_bytes()
        assert data.startswith(PNG_SIGNATURE), f"{path}: the image {src[:60]} is not a PNG"
        width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")  # the IHDR chunk
        assert width > 0 and height > 0, f"{path}: the image {src[:60]} is empty"
        images.append(data)
    links = []
    for href in reader.hrefs:
        parsed = urlparse(href)
        if parsed.scheme or href.startswith("#"):
            continue
        target = path.parent / unquote(parsed.path)
        assert target.exists(), f"{path}: the link {href} leads nowhere"
        links.append(target)
    return Page(" ".join("".join(reader.text).split()), images, links, reader.captions)
