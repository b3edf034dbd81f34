"""Matplotlib figures drawn off-screen (Agg), without pyplot's global state."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def new_figure(width: float = 7.0, height: float = 5.0) -> Figure:
    figure = Figure(figsize=(width, height), dpi=120)
    FigureCanvasAgg(figure)
    return figure


def save(figure: Figure, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.tight_layout()
    figure.savefig(path)
    return path


def section_grid(panels: list[list[dict]], path: str | Path, label: str, vmin: float, vmax: float,
                 cmap="viridis", xlabel: str = "r (mm)", ylabel: str = "z (mm)") -> Path:
    """Particles in the r-z plane, one row of panels per list of panels; each panel a dict of
    title, x and y (mm) and c (the colour value of each particle, on [vmin, vmax]), drawn to the
    same scale with one colour bar (cmap: a colour map or its name)."""
    rows, columns = len(panels), max(len(row) for row in panels)
    figure = new_figure(3.2 * columns + 1.2, 2.3 * rows)
    axes = figure.subplots(rows, columns, squeeze=False, sharex=True, sharey=True)
    image = None
    for i, row in enumerate(panels):
        for j, panel in enumerate(row):
            ax = axes[i][j]
            image = ax.scatter(panel["x"], panel["y"], c=panel["c"], s=2, cmap=cmap, vmin=vmin,
                               vmax=vmax)
            ax.set_aspect("equal")
            ax.set_title(panel["title"], fontsize=8)
            if i == rows - 1:
                ax.set_xlabel(xlabel)
            if j == 0:
                ax.set_ylabel(ylabel)
    if image is not None:
        figure.colorbar(image, ax=axes, label=label, shrink=0.8)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path)
    return path
