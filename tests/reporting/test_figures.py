"""The reports' figures on small made-up scores (issue 25, item 15): a title, one legend for the whole
figure, labelled axes, the dashed reference lines in the legend, and "not scored" unlike an F1 of 0."""

from __future__ import annotations

from pathlib import Path

import matplotlib
import numpy

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from workbench.figures import (NOT_SCORED, ZERO_HEIGHT, learning_curve_figure, learning_curve_plot,  # noqa: E402
                               per_head_figure, per_head_plot)

HEADS = ["move(A,peg,C)", "grasp(A,ring,C)", "placed(R,C,peg,P)"]
Panels = list[tuple[str, dict[str, dict[str, float | None]]]]
PANELS: Panels = [("Before", {"ours": {"move(A,peg,C)": 0.5, "grasp(A,ring,C)": 0.0, "placed(R,C,peg,P)": None},
                      "paper's": {"move(A,peg,C)": 1.0, "grasp(A,ring,C)": 0.25, "placed(R,C,peg,P)": 0.0}}),
          ("After", {"ours": {"move(A,peg,C)": 1.0, "grasp(A,ring,C)": 1.0, "placed(R,C,peg,P)": None},
                     "paper's": {"move(A,peg,C)": 1.0, "grasp(A,ring,C)": 1.0, "placed(R,C,peg,P)": 1.0}})]


@pytest.fixture(autouse=True)
def _close() -> object:
    yield
    plt.close("all")


def _legend_labels(figure: Figure) -> list[str]:
    return [text.get_text() for legend in [*figure.legends, *(a.get_legend() for a in figure.axes)] if legend
            for text in legend.get_texts()]


def _bars(figure: Figure, gid: str) -> list[object]:
    return [patch for ax in figure.axes for patch in ax.patches if patch.get_gid() == gid]


def test_per_head_has_a_title_one_legend_and_labelled_axes() -> None:
    figure = per_head_plot(PANELS, HEADS, title="Made-up scores")
    assert figure.get_suptitle() == "Made-up scores"
    assert len(figure.legends) == 1 and all(ax.get_legend() is None for ax in figure.axes)  # not one per panel
    assert _legend_labels(figure) == ["ours", "paper's", NOT_SCORED]
    assert all(ax.get_ylabel() == "micro F1" and ax.get_title(loc="left") for ax in figure.axes)
    assert figure.axes[-1].get_xlabel()


def test_not_scored_and_zero_are_told_apart() -> None:
    figure = per_head_plot(PANELS, HEADS)
    before, after = figure.axes
    unscored = _bars(figure, "not-scored")
    assert len(unscored) == 2 and all(bar.get_hatch() == "///" for bar in unscored)  # type: ignore[attr-defined]
    zeros = _bars(figure, "zero")  # ours' grasp and the paper's placed, before: a thin visible line each
    assert len(zeros) == 2 and all(bar.get_height() == ZERO_HEIGHT > 0 for bar in zeros)  # type: ignore[attr-defined]
    assert [t.get_text() for t in before.texts] == ["0", "0"] and not after.texts
    scored = [bar for bar in before.patches if bar.get_gid() is None]
    assert sorted(round(bar.get_height(), 2) for bar in scored) == [0.25, 0.5, 1.0]  # type: ignore[attr-defined]


def test_no_not_scored_entry_without_a_missing_score() -> None:
    figure = per_head_plot([("All scored", {"ours": {h: 1.0 for h in HEADS}})], HEADS)
    assert _legend_labels(figure) == ["ours"] and not _bars(figure, "not-scored")
    assert figure.get_suptitle()  # the default title


def test_learning_curve_explains_its_dashed_line_and_the_gaps() -> None:
    figure = learning_curve_plot({"actions": [(0, 0.4), (5, None), (10, 0.9)], "effects": [(0, 0.0), (10, 1.0)]},
                                 {"target: micro F1 0.95": 0.95}, xlabel="N", ylabel="micro F1", steps=False,
                                 title="Curve")
    (ax,) = figure.axes
    assert ax.get_title() == "Curve" and (ax.get_xlabel(), ax.get_ylabel()) == ("N", "micro F1")
    assert _legend_labels(figure) == ["actions", "effects", "target: micro F1 0.95", NOT_SCORED]
    [dashed] = [line for line in ax.get_lines() if line.get_linestyle() == "--"]
    assert dashed.get_label() == "target: micro F1 0.95" and numpy.asarray(dashed.get_ydata()).tolist() == [0.95, 0.95]
    [missing] = [c for c in ax.collections if c.get_gid() == "not-scored"]
    assert missing.get_offsets().tolist() == [[5.0, 0.0]]  # type: ignore[union-attr]


def test_the_figures_are_written_as_png(tmp_path: Path) -> None:
    per_head = per_head_figure(PANELS, HEADS, tmp_path / "per-head.png")
    curve = learning_curve_figure({"ours": [(0, 0.5), (3, 0.75)]}, {}, tmp_path / "curve.png")
    assert all(path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for path in (per_head, curve))
    assert not plt.get_fignums()  # each closed once written
