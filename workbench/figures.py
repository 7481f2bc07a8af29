"""The reports' pictures (matplotlib, PNG): per-head micro F1 side by side, a learning curve, and
camera frames of a scene along a plan (``wb sim show --steps``).

Every figure has a title; every plot labelled axes and one legend for the whole figure (not one per panel);
each dashed reference line is a legend entry saying what it is; a head with no score ("not scored":
no true and no predicted atom anywhere) is a grey hatched marker with its own legend entry, and an F1
of 0 a thin line in its series' colour, so the two never look alike (nor like a missing bar).

Figures are rendered off-screen (Agg) into memory and written atomically beside the report, so a
report never links to a half-written image. The ``*_plot`` functions return the Figure (tests look
at it); the ``*_figure`` functions write it.
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from workbench.io import write_bytes_atomic

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["save_figure", "per_head_figure", "per_head_plot", "learning_curve_figure", "learning_curve_plot", "head_labels",
           "scene_frames_plot", "scene_frames_figure",
           "NOT_SCORED", "ZERO_HEIGHT", "PER_HEAD_TITLE", "CURVE_TITLE"]

#: The legend entry of a head without a score.
NOT_SCORED = "not scored (no true and no predicted atom)"
#: How tall an F1 of exactly 0 is drawn: a thin line where a bar would be, never nothing.
ZERO_HEIGHT = 0.012
PER_HEAD_TITLE = "Micro F1 per head (action heads, then effect fluents)"
CURVE_TITLE = "Micro F1 as the theory is learned"
COLOURS = ("#3b6ea8", "#d08c2c", "#6a9f58", "#9b5fa5")
REFERENCE_COLOURS = ("#555555", "#9b5fa5", "#6a9f58")  # none the colour of a curve
GREY = "#9a9a9a"


def head_labels(actions: Sequence[str], fluents: Sequence[str]) -> list[str]:
    """Tick labels: action heads as they are, effect fluents marked as such."""
    return [*actions, *(f"effect {f}" for f in fluents)]


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(figure: Figure, path: Path) -> Path:
    """A finished figure as a PNG at ``path`` (atomically, without the Software stamp), closed."""
    plt = _pyplot()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110, bbox_inches="tight", metadata={"Software": None})
    plt.close(figure)
    return write_bytes_atomic(path, buffer.getvalue(), overwrite=True)


def _not_scored_handle() -> Any:
    from matplotlib.patches import Patch

    return Patch(facecolor="white", edgecolor=GREY, hatch="///", label=NOT_SCORED)


def per_head_plot(panels: Sequence[tuple[str, Mapping[str, Mapping[str, float | None]]]],
                  heads: Sequence[str], labels: Sequence[str] | None = None,
                  title: str = PER_HEAD_TITLE) -> Figure:
    """One panel per variant: for each head, one bar per series (ours, the paper's published rules).

    ``panels``: (panel title, {series: {head: micro F1 or None}}); a head with no score (None, or
    absent) gets a hatched grey marker instead of a bar. ``labels``: the x tick labels (default: the heads).
    """
    plt = _pyplot()
    from matplotlib.patches import Patch

    figure, axes = plt.subplots(len(panels), 1, figsize=(10, 1.0 + 2.6 * len(panels)), sharex=True, squeeze=False,
                                layout="constrained")
    handles: dict[str, Any] = {}
    unscored = False
    for ax, (panel, series) in zip(axes[:, 0], panels):
        width = 0.8 / max(len(series), 1)
        for number, (label, scores) in enumerate(series.items()):
            offset = (number - (len(series) - 1) / 2) * width
            colour = COLOURS[number % len(COLOURS)]
            handles.setdefault(label, Patch(facecolor=colour, label=label))
            scored = [(i + offset, scores[h]) for i, h in enumerate(heads) if scores.get(h) is not None]
            blank = [i + offset for i, h in enumerate(heads) if scores.get(h) is None]
            heights = [max(float(v or 0.0), ZERO_HEIGHT) for _, v in scored]
            for bar, (x, value) in zip(ax.bar([x for x, _ in scored], heights, width, color=colour), scored):
                if value == 0:  # a thin line where the bar would be, and its value
                    bar.set_gid("zero")
                    ax.text(x, ZERO_HEIGHT + 0.01, "0", ha="center", va="bottom", fontsize=7, color=colour)
            if blank:  # no score: a hatched grey box of a fixed small height, its own legend entry
                unscored = True
                for bar in ax.bar(blank, [0.08] * len(blank), width, facecolor="white", edgecolor=GREY, hatch="///"):
                    bar.set_gid("not-scored")
        ax.set_ylim(0, 1.05)
        ax.set_yticks([0, 0.2, 0.4, 0.6, 0.8, 1.0])
        ax.set_ylabel("micro F1")
        ax.set_title(panel, fontsize=10, loc="left")
        ax.grid(axis="y", alpha=0.3)
    last = axes[-1, 0]
    last.set_xticks(range(len(heads)))
    last.set_xticklabels(labels or heads, rotation=35, ha="right", fontsize=8)
    last.set_xlabel("head (action, or effect fluent)")
    entries = list(handles.values()) + ([_not_scored_handle()] if unscored else [])
    figure.suptitle(title)
    figure.legend(handles=entries, loc="outside lower center", ncol=min(len(entries), 3), fontsize=8, frameon=False)
    return figure


def per_head_figure(panels: Sequence[tuple[str, Mapping[str, Mapping[str, float | None]]]],
                    heads: Sequence[str], path: str | Path, labels: Sequence[str] | None = None,
                    title: str = PER_HEAD_TITLE) -> Path:
    """:func:`per_head_plot`, written as a PNG to ``path``."""
    return save_figure(per_head_plot(panels, heads, labels, title), Path(path))


def learning_curve_plot(curves: Mapping[str, Sequence[tuple[int, float | None]]],
                        references: Mapping[str, float | None],
                        xlabel: str = "expert answers so far", ylabel: str = "micro F1 (mean over action heads)",
                        steps: bool = True, title: str = CURVE_TITLE) -> Figure:
    """Lines of (x, F1) points, one per curve, with horizontal reference lines (dashed, each a legend
    entry: its label says what it is). A point without a score (None) is a hatched grey marker on the
    x axis, in the legend as "not scored", never a gap that reads as a drop.

    ``steps``: a theory holds until the next point (the refinement's answers); else the points are
    joined straight and the x ticks are the points' x (a few measured sizes, the offline curve)."""
    plt = _pyplot()
    figure, ax = plt.subplots(figsize=(8, 4.0), layout="constrained")
    missing: list[int] = []
    for label, points in curves.items():
        shown = [(x, y) for x, y in points if y is not None]
        missing += [x for x, y in points if y is None]
        ax.plot([x for x, _ in shown], [y for _, y in shown], marker="o", markersize=3,
                drawstyle="steps-post" if steps else "default", label=label)
    if not steps:
        ax.set_xticks(sorted({x for points in curves.values() for x, _ in points}))
    for number, (label, value) in enumerate(references.items()):
        if value is not None:
            ax.axhline(value, linestyle="--", linewidth=1, color=REFERENCE_COLOURS[number % len(REFERENCE_COLOURS)],
                       label=label)
    if missing:
        ax.scatter(missing, [0.0] * len(missing), marker="X", s=40, color=GREY, label=NOT_SCORED, zorder=3,
                   clip_on=False, gid="not-scored")
    ax.set_ylim(0, 1.05)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.set_title(title)
    ax.legend(fontsize=8, loc="lower right")
    return figure


def learning_curve_figure(curves: Mapping[str, Sequence[tuple[int, float | None]]],
                          references: Mapping[str, float | None], path: str | Path,
                          xlabel: str = "expert answers so far", ylabel: str = "micro F1 (mean over action heads)",
                          steps: bool = True, title: str = CURVE_TITLE) -> Path:
    """:func:`learning_curve_plot`, written as a PNG to ``path``."""
    return save_figure(learning_curve_plot(curves, references, xlabel, ylabel, steps, title), Path(path))


def scene_frames_plot(panels: Sequence[tuple[str, Any]], title: str) -> Figure:
    """Camera frames side by side (at most three to a row; four as two by two), each panel titled, the
    figure titled; the images at about their own pixel size (a frame has no axes and needs no legend).

    ``panels``: (panel title, (H, W, 3) uint8 image), all the same size."""
    import math

    plt = _pyplot()
    count = len(panels)
    columns = 2 if count == 4 else min(count, 3)
    rows = math.ceil(count / columns)
    height, width = panels[0][1].shape[:2]
    dpi = 110  # save_figure's
    figure, axes = plt.subplots(rows, columns, figsize=(columns * width / dpi, rows * (height / dpi + 0.3) + 0.4),
                                squeeze=False, layout="constrained")
    for ax, (name, image) in zip(axes.flat, panels):
        ax.imshow(image, interpolation="nearest")
        ax.set_title(name, fontsize=9, loc="left")
    for ax in axes.flat:
        ax.set_axis_off()
    figure.suptitle(title)
    return figure


def scene_frames_figure(panels: Sequence[tuple[str, Any]], title: str, path: str | Path) -> Path:
    """:func:`scene_frames_plot`, written as a PNG to ``path``."""
    return save_figure(scene_frames_plot(panels, title), Path(path))
