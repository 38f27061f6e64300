"""The textured toys of seed 000 (Sec. VI, Fig. 4), generated:
``python -m drake_curio.experiments.icub_toys.toy_models`` writes
``models/toys/textured/`` (an SDF per toy, and the OBJ, MTL and PNG atlas of
the parts whose faces differ, and the fur textures).

The plain toys (``models/toys/*.sdf``) are coloured primitives: every view
of a toy carries the same few colours, so one view of it recognises all of
its evaluation views (docs/results/icub-toys.md).  The source's toys "are
more challenging to recognize because their appearance is different
depending on their side (generally their color, but also their size - in
the case of cubes and bear)"; here:

``dog``    grey fur all over, dark eyes and nose at the front ("its color
           and shape are quite different from the others": easy);
``ball``   a purple and a blue half, each with a seam pattern of its own
           ("because the two sides of the ball are of different colors,
           more samples are required");
``bear``   red fur, a beige belly and muzzle at the front; its red is the
           cubes' red ("it can be confused with the cubes which also have
           red parts");
``car``    the cubes' yellow, with printed doors, windows, a grille and a
           number on the roof ("the same color as parts of the cubes, and
           almost the same shape as some views of the cubes (when a lateral
           view shows only the yellow cubes)");
``cubes``  four toy blocks in a 2 x 2 x 1 slab, a letter or a shape printed
           on every face: yellow on one large face, red and green on the
           other, lateral faces of two blocks each, one of them both yellow
           ("a frontal view consists of four cubes, while a lateral view
           consists of two cubes only, and depending on the side it could be
           yellow or red/green").

Textures come from generators of fixed seeds, so the module writes the same
files on every run.  Mass and inertia are the plain toys' (read from their
SDFs), and so is the collision geometry but in two ways:

* the cubes' slab has its own;
* a sphere (the ball, the bear's body and head) collides as a convex
  polyhedron inscribed in it (:func:`icosphere`, 80 faces): a rigid sphere
  on a rigid table rolls for ever, where a stuffed toy's cloth flattens
  into a contact patch and stops it (with spheres, a bear on its side
  rolled 20 cm in the 4 s after a 1 s settle, and a pushed ball off the
  table when the world waited for rest: docs/results/icub-toys.md).
"""

from __future__ import annotations

import re
import zlib
from pathlib import Path

import numpy as np

from drake_curio.atomic import write_atomic
from drake_curio.scenes.stl import write_obj

TILE = 128
"""Pixels of a texture tile's side."""
YELLOW, RED, GREEN = (0.95, 0.8, 0.1), (0.82, 0.1, 0.1), (0.1, 0.62, 0.2)
"""The colours the toys share (Sec. VI: the car and the cubes' yellow, the bear and the cubes' red)."""
GREY, BEIGE, PURPLE, BLUE = (0.55, 0.55, 0.56), (0.95, 0.8, 0.65), (0.5, 0.15, 0.65), (0.1, 0.3, 0.85)
DARK, WHITE, GLASS = (0.12, 0.12, 0.12), (0.97, 0.97, 0.95), (0.3, 0.45, 0.6)
FACES = ("+x", "-x", "+y", "-y", "+z", "-z")
_AXES = {"+x": ((1, 0, 0), (0, 1, 0), (0, 0, 1)), "-x": ((-1, 0, 0), (0, -1, 0), (0, 0, 1)),
         "+y": ((0, 1, 0), (-1, 0, 0), (0, 0, 1)), "-y": ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
         "+z": ((0, 0, 1), (1, 0, 0), (0, 1, 0)), "-z": ((0, 0, -1), (1, 0, 0), (0, -1, 0))}
"""Per face: its outward normal, and the directions of its tile's u and v (u x v = the normal: the tile
is seen unmirrored from outside)."""
CUBE, GAP = 0.04, 0.001
"""A block's side and the gap between two blocks (m)."""


def _rng(name: str) -> np.random.Generator:
    return np.random.default_rng(zlib.crc32(name.encode()))


def _pixels(colour) -> np.ndarray:
    return np.asarray(colour, dtype=float) * 255.0


def _plain_tile(colour, size: int) -> np.ndarray:
    return np.tile(np.round(_pixels(colour)).astype(np.uint8), (size, size, 1))


# -- textures (RGB uint8) ---------------------------------------------------------
def fur(colour, name: str, size: int = TILE) -> np.ndarray:
    """Fur of ``colour``: a smooth brightness variation (+-12 %) and short strokes of darker and lighter hair."""
    import cv2

    rng = _rng(name)
    smooth = cv2.resize(rng.normal(size=(8, 8)), (size, size), interpolation=cv2.INTER_CUBIC)
    image = _pixels(colour)[None, None, :] * (1.0 + 0.12 * np.clip(smooth, -2, 2) / 2)[..., None]
    for _ in range(size * size // 40):
        x, y = rng.uniform(0, size, 2)
        angle, length = rng.uniform(0, np.pi), rng.uniform(3, 8)
        end = (int(x + length * np.cos(angle)), int(y + length * np.sin(angle)))
        shade = _pixels(colour) * rng.uniform(0.65, 1.3)
        cv2.line(image, (int(x), int(y)), end, np.clip(shade, 0, 255).tolist(), 1, cv2.LINE_AA)
    return np.round(np.clip(image, 0, 255)).astype(np.uint8)


def printed(colour, mark: str, ink=WHITE, size: int = TILE) -> np.ndarray:
    """A toy block's face: ``colour`` with a darker rim and ``mark`` printed in ``ink``: one letter or
    digit, or a shape (circle, triangle, square, star, cross, ring)."""
    import cv2

    image = _plain_tile(colour, size)
    cv2.rectangle(image, (0, 0), (size - 1, size - 1), (_pixels(colour) * 0.7).tolist(), size // 16)
    ink, c, r = _pixels(ink).tolist(), size // 2, size * 3 // 10
    if mark == "circle":
        cv2.circle(image, (c, c), r, ink, -1, cv2.LINE_AA)
    elif mark == "ring":
        cv2.circle(image, (c, c), r, ink, size // 12, cv2.LINE_AA)
    elif mark in ("triangle", "square", "star"):
        corners = {"triangle": 3, "square": 4, "star": 10}[mark]
        angles = np.pi / 2 + 2 * np.pi * np.arange(corners) / corners + (np.pi / 4 if mark == "square" else 0)
        radii = np.where(np.arange(corners) % 2, r * 0.45, r) if mark == "star" else np.full(corners, r)
        points = np.c_[c + radii * np.cos(angles), c - radii * np.sin(angles)].astype(np.int32)
        cv2.fillPoly(image, [points], ink, cv2.LINE_AA)
    elif mark == "cross":
        for a, b in (((c - r, c - r), (c + r, c + r)), ((c - r, c + r), (c + r, c - r))):
            cv2.line(image, a, b, ink, size // 9, cv2.LINE_AA)
    else:
        scale = size / 40
        (w, h), _ = cv2.getTextSize(mark, cv2.FONT_HERSHEY_SIMPLEX, scale, size // 16)
        cv2.putText(image, mark, (c - w // 2, c + h // 2), cv2.FONT_HERSHEY_SIMPLEX, scale, ink, size // 16,
                    cv2.LINE_AA)
    return image


def panel(colour, drawing: str, size: int = TILE) -> np.ndarray:
    """A face of the car or a half of the ball: ``colour`` with ``drawing``."""
    import cv2

    image = _plain_tile(colour, size)
    dark, white, glass, s = _pixels(DARK).tolist(), _pixels(WHITE).tolist(), _pixels(GLASS).tolist(), size
    if drawing == "grille":
        cv2.rectangle(image, (s // 4, s // 3), (3 * s // 4, 2 * s // 3), dark, -1)
        for x in range(s // 4 + s // 16, 3 * s // 4, s // 10):
            cv2.line(image, (x, s // 3), (x, 2 * s // 3), _pixels(GREY).tolist(), 2)
    elif drawing == "plate":
        cv2.rectangle(image, (s // 5, s // 3), (4 * s // 5, 2 * s // 3), white, -1)
        cv2.putText(image, "C42", (s // 4, 3 * s // 5), cv2.FONT_HERSHEY_SIMPLEX, s / 100, dark, 2, cv2.LINE_AA)
    elif drawing == "door":
        cv2.rectangle(image, (s // 4, s // 8), (3 * s // 4, 7 * s // 8), dark, 2)
        cv2.line(image, (0, s // 2), (s, s // 2), dark, s // 14)
        cv2.rectangle(image, (s // 2 + s // 10, s // 3), (s // 2 + s // 5, s // 3 + s // 16), dark, -1)
    elif drawing == "hood":
        for y in (s // 3, 2 * s // 3):
            cv2.line(image, (0, y), (s, y), dark, s // 12)
    elif drawing in ("windows", "windshield"):
        boxes = [(s // 10, s // 6, s // 2 - s // 20, 5 * s // 6), (s // 2 + s // 20, s // 6, 9 * s // 10, 5 * s // 6)]
        for x0, y0, x1, y1 in boxes if drawing == "windows" else [(s // 10, s // 8, 9 * s // 10, 7 * s // 8)]:
            cv2.rectangle(image, (x0, y0), (x1, y1), glass, -1)
    elif drawing == "roof":
        cv2.circle(image, (s // 2, s // 2), s * 3 // 10, white, -1, cv2.LINE_AA)
        cv2.putText(image, "7", (s // 2 - s // 8, s // 2 + s // 7), cv2.FONT_HERSHEY_SIMPLEX, s / 45, dark,
                    s // 20, cv2.LINE_AA)
    elif drawing == "meridians":  # a tile spans one half's longitude (u) and latitude (v)
        for x in range(0, s, s // 6):
            cv2.line(image, (x, 0), (x, s), dark, 2)
    elif drawing == "latitudes":
        for y in range(s // 5, s, s // 5):
            cv2.line(image, (0, y), (s, y), white, 3)
    elif drawing not in ("plain",):
        raise ValueError(f"toy_models.panel: unknown drawing {drawing!r}")
    return image


# -- meshes --------------------------------------------------------------------------------
class Atlas:
    """Texture tiles in one image (a grid), and meshes whose faces take their
    texture coordinates in it: one OBJ, one MTL and one PNG per toy."""

    def __init__(self, tiles: list[np.ndarray]):
        self.tiles, self.columns = tiles, int(np.ceil(np.sqrt(len(tiles))))
        self.rows = int(np.ceil(len(tiles) / self.columns))
        self.vertices, self.uvs, self.faces = [], [], []

    def uv(self, tile: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Tile ``tile``'s (u, v) in [0, 1]^2 in the atlas (OBJ's v runs up from the image's bottom),
        kept half a pixel inside the tile."""
        inset = 0.5 / TILE
        u, v = inset + (1 - 2 * inset) * np.asarray(u), inset + (1 - 2 * inset) * np.asarray(v)
        row, column = divmod(tile, self.columns)
        return np.c_[(column + u) / self.columns, 1 - (row + 1 - v) / self.rows]

    def add(self, vertices, uvs, faces) -> None:
        self.faces.append(np.asarray(faces) + sum(len(v) for v in self.vertices))
        self.vertices.append(np.asarray(vertices, dtype=float))
        self.uvs.append(np.asarray(uvs, dtype=float))

    def box(self, centre, size, tiles: dict[str, int]) -> None:
        """An axis-aligned box, face ``f`` (one of FACES) textured with tile ``tiles[f]``."""
        centre, half = np.asarray(centre, dtype=float), np.asarray(size, dtype=float) / 2
        for face in FACES:
            normal, u, v = (np.asarray(axis) * half for axis in _AXES[face])
            corners = [centre + normal + du * u + dv * v for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
            self.add(corners, self.uv(tiles[face], [0, 1, 1, 0], [0, 0, 1, 1]), [[0, 1, 2], [0, 2, 3]])

    def half_sphere(self, centre, radius: float, axis_sign: int, tile: int, n: int = 24) -> None:
        """The half (x >= 0 for ``axis_sign`` 1, x <= 0 for -1) of a sphere about the x axis, its longitude
        along the tile's u and its latitude along v."""
        theta = np.linspace(0, np.pi / 2, n // 2 + 1) if axis_sign > 0 else np.linspace(np.pi / 2, np.pi, n // 2 + 1)
        points, faces, t, p = lat_long(theta, np.linspace(0, 2 * np.pi, 2 * n + 1))
        u, v = p / (2 * np.pi), (t - theta[0]) / (np.pi / 2)
        self.add(np.asarray(centre) + radius * points, self.uv(tile, u, v), faces)

    def write(self, folder: Path, name: str) -> None:
        image = np.zeros((self.rows * TILE, self.columns * TILE, 3), dtype=np.uint8)
        for k, tile in enumerate(self.tiles):
            row, column = divmod(k, self.columns)
            image[row * TILE:(row + 1) * TILE, column * TILE:(column + 1) * TILE] = tile
        write_png(folder / f"{name}.png", image)
        write_atomic(folder / f"{name}.mtl", f"newmtl {name}\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nmap_Kd {name}.png\n")
        write_obj(folder / f"{name}.obj", np.concatenate(self.vertices), np.concatenate(self.faces),
                  np.concatenate(self.uvs), (f"{name}.mtl", name))


def lat_long(theta: np.ndarray, phi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(points, faces, theta, phi) of the unit sphere's grid about the x axis at polar angles ``theta`` and
    longitudes ``phi``: the points and each one's angles flattened alike, two triangles per grid cell."""
    t, p = np.meshgrid(theta, phi, indexing="ij")
    points = np.stack([np.cos(t), np.sin(t) * np.cos(p), np.sin(t) * np.sin(p)], -1).reshape(-1, 3)
    index = np.arange(t.size).reshape(t.shape)
    a, b, c, d = index[:-1, :-1], index[1:, :-1], index[1:, 1:], index[:-1, 1:]
    faces = np.stack([np.stack([a, b, c], -1), np.stack([a, c, d], -1)], -2).reshape(-1, 3)
    return points, faces, t.ravel(), p.ravel()


def uv_sphere(n: int = 24) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(vertices, faces, uvs) of a unit sphere whose texture wraps once around it (longitude along u, polar
    angle along v): Drake's renderer gives its own spheres no texture coordinates, so a furred sphere is drawn
    as this mesh, scaled."""
    points, faces, t, p = lat_long(np.linspace(0, np.pi, n + 1), np.linspace(0, 2 * np.pi, 2 * n + 1))
    return points, faces, np.c_[p / (2 * np.pi), 1 - t / np.pi]


def icosphere(subdivisions: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """(vertices, faces) of a unit geodesic sphere: an icosahedron whose faces are cut in four
    ``subdivisions`` times, the new vertices pushed out to the sphere (20 x 4^k faces)."""
    t = (1 + np.sqrt(5)) / 2
    vertices = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
                (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
             (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    points = [np.asarray(v, dtype=float) / np.linalg.norm(v) for v in vertices]
    for _ in range(subdivisions):
        middles: dict[tuple[int, int], int] = {}
        cut = []
        for a, b, c in faces:
            ab, bc, ca = (_middle(points, middles, i, j) for i, j in ((a, b), (b, c), (c, a)))
            cut += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = cut
    return np.array(points), np.array(faces)


FRICTION = (0.5, 0.4)
"""The toys' (static, dynamic) Coulomb friction: cloth and plastic on a wooden table (Drake's default is 1)."""


def _contact(lines: list[str]) -> list[str]:
    """The collision lines with the toys' friction (FRICTION) added to their contact properties."""
    friction = (f"<drake:mu_static>{FRICTION[0]:g}</drake:mu_static>"
                f"<drake:mu_dynamic>{FRICTION[1]:g}</drake:mu_dynamic></drake:proximity_properties>")
    return [line.replace("</drake:proximity_properties>", friction) for line in lines]


def _middle(points: list, middles: dict, a: int, b: int) -> int:
    """The index of the point on the unit sphere between points ``a`` and ``b``, added once per edge."""
    key = (min(a, b), max(a, b))
    if key not in middles:
        point = points[a] + points[b]
        points.append(point / np.linalg.norm(point))
        middles[key] = len(points) - 1
    return middles[key]


def _spheres_as(line: str, mesh: str, convex: bool = False) -> str:
    """``line`` with every sphere replaced by the unit mesh ``mesh`` (in models/toys/textured) scaled to its radius."""
    def scaled(found) -> str:
        r = found.group(1)
        return (f"<mesh><uri>package://drake_curio/toys/textured/{mesh}</uri><scale>{r} {r} {r}</scale>"
                + ("<drake:declare_convex/>" if convex else "") + "</mesh>")

    return re.sub(r"<sphere><radius>([^<]*)</radius></sphere>", scaled, line)


def _convex_spheres(lines: list[str]) -> list[str]:
    """The collision lines with every sphere replaced by the inscribed :func:`icosphere` (module docstring)."""
    return _contact([_spheres_as(line, "icosphere.obj", convex=True) for line in lines])


def write_png(path: Path, image: np.ndarray) -> None:
    """An RGB uint8 image as a PNG, atomically."""
    import cv2

    found, data = cv2.imencode(".png", cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    if not found:
        raise RuntimeError(f"toy_models: could not encode {path}")
    write_atomic(path, data.tobytes())


# -- the toys --------------------------------------------------------------------------------
def _colour(rgb) -> str:
    return " ".join(f"{c:g}" for c in rgb)


def _mesh_visual(toy: str) -> str:
    """The visual of ``toy``'s mesh, whose MTL gives its material."""
    return (f'      <visual name="{toy}"><pose>0 0 0 0 0 0</pose><geometry><mesh>'
            f"<uri>package://drake_curio/toys/textured/{toy}.obj</uri></mesh></geometry></visual>")


def _sdf(toy: str, comment: str, lines: list[str]) -> str:
    return "\n".join(['<?xml version="1.0"?>', f"<!-- {comment} -->",
                      "<!-- Written by drake_curio.experiments.icub_toys.toy_models (its docstring says how). -->",
                      '<sdf version="1.9">', f'  <model name="{toy}">', f'    <link name="{toy}">', *lines,
                      "    </link>", "  </model>", "</sdf>", ""])


def _plain(toy: str, plain: Path) -> list[str]:
    return plain.joinpath(f"{toy}.sdf").read_text().splitlines()


def _physics(lines: list[str]) -> list[str]:
    """The plain model's inertial and collision lines."""
    return [line for line in lines if line.strip().startswith(("<inertial>", "<collision"))]


FUR = {GREY: "grey", (0.4, 0.4, 0.41): "dark_grey", (0.7, 0.7, 0.7): "light_grey", (0.8, 0.1, 0.1): "red",
       BEIGE: "beige"}
"""The furred parts of the plain dog and bear, by their colour there: the fur texture each gets."""


def furred(toy: str, plain: Path, folder: Path) -> str:
    """The dog or the bear: the plain model's parts, its spheres and boxes of the furred colours in fur
    (Drake's renderer gives a cylinder no texture coordinates: the legs, arms and tail keep their colour;
    its spheres are drawn as :func:`uv_sphere` meshes, which have them)."""
    lines, visuals = _plain(toy, plain), []
    for line in lines:
        found = re.search(r"<diffuse>([^<]*) 1</diffuse>", line)
        colour = tuple(float(c) for c in found.group(1).split()) if found else None
        if line.strip().startswith("<visual") and colour in FUR and "<cylinder>" not in line:  # (no UVs: plain)
            texture = f"fur_{FUR[colour]}.png"
            write_png(folder / texture, fur(RED if FUR[colour] == "red" else colour, f"{toy}-{texture}"))
            line = line.replace(found.group(0),
                                f"<diffuse>1 1 1 1</diffuse><drake:diffuse_map>{texture}</drake:diffuse_map>")
            line = _spheres_as(line, "uv_sphere.obj")
        if line.strip().startswith("<visual"):
            visuals.append(line)
    physics = _physics(lines)
    comment = re.search(r"<!-- (.*?) -->", "\n".join(lines)).group(1)
    return _sdf(toy, f"{comment} Its fur is textured; its spheres collide as polyhedra.",
                [physics[0], *visuals, *_convex_spheres(physics[1:])])


def ball(plain: Path, folder: Path) -> str:
    atlas = Atlas([panel(PURPLE, "meridians"), panel(BLUE, "latitudes")])
    atlas.half_sphere((0, 0, 0.05), 0.05, 1, 0)
    atlas.half_sphere((0, 0, 0.05), 0.05, -1, 1)
    atlas.write(folder, "ball")
    physics = _convex_spheres(_physics(_plain("ball", plain)))
    return _sdf("ball", "Ball with a purple half (+x), seams along its meridians, and a blue half with white rings "
                "(seed 000); it collides as a polyhedron. Model frame at the centre of its footprint on the table.",
                [physics[0], _mesh_visual("ball"), *physics[1:]])


def car(plain: Path, folder: Path) -> str:
    drawings = {"+x": "grille", "-x": "plate", "+y": "door", "-y": "door", "+z": "hood", "-z": "plain"}
    cabin = {"+x": "windshield", "-x": "windshield", "+y": "windows", "-y": "windows", "+z": "roof", "-z": "plain"}
    tiles = [panel(YELLOW, d) for d in dict.fromkeys([*drawings.values(), *cabin.values()])]
    names = list(dict.fromkeys([*drawings.values(), *cabin.values()]))
    atlas = Atlas(tiles)
    atlas.box((0, 0, 0.03), (0.16, 0.075, 0.03), {f: names.index(d) for f, d in drawings.items()})
    atlas.box((-0.015, 0, 0.06), (0.08, 0.065, 0.03), {f: names.index(d) for f, d in cabin.items()})
    atlas.write(folder, "car")
    lines = _plain("car", plain)
    small = [line for line in lines if line.strip().startswith("<visual")
             and not re.search(r'name="(body|cabin|windshield)"', line)]
    return _sdf("car", "Yellow toy car (seed 000), the cubes' yellow: a grille and white headlights at the front "
                "(+x), a number plate and red lights at the back, doors on the sides, windows on the cabin, a "
                "number on the roof, black wheels. Model frame at the centre of its footprint on the table.",
                [_physics(lines)[0], _mesh_visual("car"), *small, *_contact(_physics(lines)[1:])])


BLOCKS = {  # block (x sign, y sign) -> face -> (colour, mark); the slab lies on -z, its large faces up and down
    (1, 1): {"+z": (YELLOW, "A"), "-z": (RED, "circle"), "+x": (YELLOW, "3"), "+y": (GREEN, "star")},
    (1, -1): {"+z": (YELLOW, "B"), "-z": (GREEN, "triangle"), "+x": (YELLOW, "5"), "-y": (YELLOW, "K")},
    (-1, 1): {"+z": (YELLOW, "C"), "-z": (GREEN, "square"), "-x": (RED, "ring"), "+y": (RED, "M")},
    (-1, -1): {"+z": (YELLOW, "D"), "-z": (RED, "cross"), "-x": (GREEN, "8"), "-y": (RED, "star")},
}
"""The cubes' printed faces: the large faces yellow (+z) and red and green (-z); the lateral faces two blocks
each, +x both yellow; a block's faces against its neighbours are hidden (plain, its +z colour)."""


def cubes(folder: Path) -> str:
    tiles, atlas_faces = [], []
    for (sx, sy), faces in BLOCKS.items():
        own = {}
        for face in FACES:
            colour, mark = faces.get(face, (faces["+z"][0], "plain"))
            ink = DARK if colour == YELLOW else WHITE
            tiles.append(printed(colour, mark, ink) if mark != "plain" else panel(colour, "plain"))
            own[face] = len(tiles) - 1
        atlas_faces.append(((sx * (CUBE + GAP) / 2, sy * (CUBE + GAP) / 2, CUBE / 2), own))
    atlas = Atlas(tiles)
    for centre, own in atlas_faces:
        atlas.box(centre, (CUBE - GAP,) * 2 + (CUBE - GAP,), own)
    atlas.write(folder, "cubes")
    side, height, mass = 2 * CUBE + GAP, CUBE, 0.08
    ixx = mass * (side ** 2 + height ** 2) / 12
    izz = mass * 2 * side ** 2 / 12
    contact = ("<drake:proximity_properties><drake:point_contact_stiffness>2e4</drake:point_contact_stiffness>"
               "<drake:hunt_crossley_dissipation>1.0</drake:hunt_crossley_dissipation></drake:proximity_properties>")
    return _sdf("cubes", "Four toy blocks of yellow, red and green in a 2 x 2 x 1 slab (seed 000), a letter or a "
                "shape printed on every face: yellow on top, red and green below, two blocks on each lateral face "
                "(+x both yellow). Model frame at the centre of its footprint on the table.",
                [f"      <inertial><pose>0 0 {height / 2:g} 0 0 0</pose><mass>{mass:g}</mass><inertia><ixx>{ixx:.6g}</ixx>"
                 f"<iyy>{ixx:.6g}</iyy><izz>{izz:.6g}</izz><ixy>0</ixy><ixz>0</ixz><iyz>0</iyz></inertia></inertial>",
                 _mesh_visual("cubes"),
                 *_contact([f'      <collision name="slab_c"><pose>0 0 {height / 2:g} 0 0 0</pose><geometry><box>'
                            f"<size>{side:g} {side:g} {height:g}</size></box></geometry>{contact}</collision>"])])


def directives(plain: str) -> str:
    """The textured set's model directives: the plain set's (text ``plain``) with the toys' paths changed."""
    header = "# Written by drake_curio.experiments.icub_toys.toy_models from icub_toys.dmd.yaml: the textured toys.\n"
    return header + plain.replace("package://drake_curio/toys/", "package://drake_curio/toys/textured/")


def write_toys(plain: Path, folder: Path) -> list[Path]:
    """Every textured toy's files into ``folder``, from the plain models in ``plain``; the SDFs written."""
    folder.mkdir(parents=True, exist_ok=True)
    write_obj(folder / "icosphere.obj", *icosphere())
    write_obj(folder / "uv_sphere.obj", *uv_sphere())
    sdfs = {"dog": furred("dog", plain, folder), "ball": ball(plain, folder), "bear": furred("bear", plain, folder),
            "car": car(plain, folder), "cubes": cubes(folder)}
    for toy, text in sdfs.items():
        write_atomic(folder / f"{toy}.sdf", text)
    return [folder / f"{toy}.sdf" for toy in sdfs]


if __name__ == "__main__":
    from drake_curio.scenes.packages import models_dir

    for path in write_toys(models_dir() / "toys", models_dir() / "toys" / "textured"):
        print(path)
    source = models_dir() / "directives" / "icub_toys.dmd.yaml"
    target = source.with_name("icub_toys_textured.dmd.yaml")
    write_atomic(target, directives(source.read_text()))
    print(target)
