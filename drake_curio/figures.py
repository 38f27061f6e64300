"""Matplotlib figures, drawn without a display (Agg) and saved atomically; below every layer."""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from drake_curio.atomic import write_atomic  # noqa: E402

__all__ = ["moving_average", "plt", "save"]


def moving_average(values, rate: float) -> list[float]:
    """The exponential moving average m(k) = (1 - rate) m(k - 1) + rate v(k), m(0) = v(0)."""
    out = []
    for value in values:
        out.append(float(value) if not out else (1 - rate) * out[-1] + rate * float(value))
    return out


def save(figure, path: Path) -> Path:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=120, bbox_inches="tight")
    plt.close(figure)
    write_atomic(path, buffer.getvalue())
    return path
