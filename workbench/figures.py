"""The reports' pictures (matplotlib, PNG): per-head micro F1 side by side, and a learning curve.

Figures are rendered off-screen (Agg) into memory and written atomically beside the report, so a
report never links to a half-written image.
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from pathlib import Path

from workbench.io import write_bytes_atomic

__all__ = ["per_head_figure", "learning_curve_figure", "head_labels"]


def head_labels(actions: Sequence[str], fluents: Sequence[str]) -> list[str]:
    """Tick labels: action heads as they are, effect fluents marked as such."""
    return [*actions, *(f"effect {f}" for f in fluents)]


def _save(figure: object, path: Path) -> Path:
    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110, bbox_inches="tight",  # type: ignore[attr-defined]
                   metadata={"Software": None})
    plt.close(figure)  # type: ignore[arg-type]
    return write_bytes_atomic(path, buffer.getvalue(), overwrite=True)


def per_head_figure(panels: Sequence[tuple[str, Mapping[str, Mapping[str, float | None]]]],
                    heads: Sequence[str], path: str | Path, labels: Sequence[str] | None = None) -> Path:
    """One panel per variant: for each head, one bar per series (ours, the paper's published rules).

    ``panels``: (title, {series: {head: micro F1 or None}}); a head with no score gets "–" instead of a bar.
    ``labels``: the x tick labels (default: the heads).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(len(panels), 1, figsize=(10, 2.6 * len(panels)), sharex=True, squeeze=False)
    colours = ("#3b6ea8", "#d08c2c", "#6a9f58", "#9b5fa5")
    for ax, (title, series) in zip(axes[:, 0], panels):
        width = 0.8 / max(len(series), 1)
        for number, (label, scores) in enumerate(series.items()):
            offset = (number - (len(series) - 1) / 2) * width
            values = [scores.get(head) for head in heads]
            ax.bar([i + offset for i in range(len(heads))], [v or 0.0 for v in values], width,
                   color=colours[number % len(colours)], label=label)
            for index, value in enumerate(values):
                if value is None:
                    ax.text(index + offset, 0.02, "–", ha="center", va="bottom", fontsize=8)
        ax.set_ylim(0, 1.3)  # room above 1 for the legend
        ax.set_yticks([0, 0.2, 0.4, 0.6, 0.8, 1.0])
        ax.set_ylabel("micro F1")
        ax.set_title(title, fontsize=10, loc="left")
        ax.grid(axis="y", alpha=0.3)
        ax.legend(fontsize=8, loc="upper right", ncol=len(series), frameon=False)
    last = axes[-1, 0]
    last.set_xticks(range(len(heads)))
    last.set_xticklabels(labels or heads, rotation=35, ha="right", fontsize=8)
    return _save(figure, Path(path))


def learning_curve_figure(curves: Mapping[str, Sequence[tuple[int, float | None]]],
                          references: Mapping[str, float | None], path: str | Path,
                          xlabel: str = "expert answers so far", ylabel: str = "micro F1 (mean over action heads)",
                          steps: bool = True) -> Path:
    """Lines of (x, F1) points, one per curve, with horizontal reference lines (dashed).

    ``steps``: a theory holds until the next point (the refinement's answers); else the points are
    joined straight and the x ticks are the points' x (a few measured sizes, the offline curve)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, ax = plt.subplots(figsize=(8, 3.6))
    for label, points in curves.items():
        shown = [(x, y) for x, y in points if y is not None]
        ax.plot([x for x, _ in shown], [y for _, y in shown], marker="o", markersize=3,
                drawstyle="steps-post" if steps else "default", label=label)
    if not steps:
        ax.set_xticks(sorted({x for points in curves.values() for x, _ in points}))
    for number, (label, value) in enumerate(references.items()):
        if value is not None:
            ax.axhline(value, linestyle="--", linewidth=1, color=("#d08c2c", "#9b5fa5", "#6a9f58")[number % 3],
                       label=label)
    ax.set_ylim(0, 1.05)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    return _save(figure, Path(path))
