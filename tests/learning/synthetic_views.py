"""Synthetic overhead RGB-D views of textured flat objects on a tilted
table, for the recogniser's tests: each object a square texture of its own
colour with random discs and lines (seeded by its name), pasted rotated,
scaled and moved, 5 cm above the table in the depth image."""

import cv2
import numpy as np

OBJECTS = {"dog": (128, 128, 128), "ball": (120, 40, 160), "bear": (200, 30, 30), "car": (230, 200, 20)}
SIZE = 120


def texture(name: str) -> np.ndarray:
    rng = np.random.default_rng(list(OBJECTS).index(name) + 1)
    image = np.full((SIZE, SIZE, 3), OBJECTS[name], np.uint8)
    for _ in range(40):
        colour = tuple(int(x) for x in rng.integers(0, 255, 3))
        cv2.circle(image, tuple(int(x) for x in rng.integers(0, SIZE, 2)), int(rng.integers(3, 12)), colour, -1)
    for _ in range(15):
        start, end = rng.integers(0, SIZE, 2), rng.integers(0, SIZE, 2)
        cv2.line(image, tuple(int(x) for x in start), tuple(int(x) for x in end), (0, 0, 0), 2)
    return image


def view(name: str, rng: np.random.Generator, shape=(480, 640)) -> tuple[np.ndarray, np.ndarray]:
    """(RGB uint8, depth float32 metres) of ``name`` in a random pose."""
    colour = np.clip(np.full((*shape, 3), (180, 150, 110), float) + rng.normal(0, 3, (*shape, 3)), 0, 255)
    colour = colour.astype(np.uint8)
    depth = 1.0 + np.linspace(0.0, 0.02, shape[1])[None, :] + np.linspace(0.0, 0.01, shape[0])[:, None]
    transform = cv2.getRotationMatrix2D((SIZE / 2, SIZE / 2), rng.uniform(0, 360), rng.uniform(0.9, 1.1))
    transform[:, 2] += rng.uniform([200, 150], [440, 330]) - SIZE / 2
    pasted = cv2.warpAffine(texture(name), transform, (shape[1], shape[0]))
    mask = cv2.warpAffine(np.full((SIZE, SIZE), 255, np.uint8), transform, (shape[1], shape[0])) > 128
    colour[mask] = pasted[mask]
    depth[mask] -= 0.05
    return colour, depth.astype(np.float32)


def empty(rng: np.random.Generator, shape=(480, 640)) -> tuple[np.ndarray, np.ndarray]:
    colour, depth = view("dog", rng, shape)
    depth = 1.0 + np.linspace(0.0, 0.02, shape[1])[None, :] + np.linspace(0.0, 0.01, shape[0])[:, None]
    return colour, depth.astype(np.float32)
