"""The book's table and log-axis helpers (book/book_data.py)."""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "book"))
import book_data  # noqa: E402


def label_boxes(axis):
    fig = axis.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    ticks = axis.get_major_ticks() + axis.get_minor_ticks()
    labels = [t.label1 for t in ticks if t.label1.get_visible() and t.label1.get_text()
              and axis.axes.get_xlim()[0] <= t.get_loc() <= axis.axes.get_xlim()[1]]
    return sorted((label.get_window_extent(renderer) for label in labels), key=lambda b: b.x0)


@pytest.mark.parametrize("span", [(1.2, 9.0), (2.0, 30.0), (4.0, 60.0), (0.003, 40.0), (0.02, 0.04), (0.005, 0.02)])
def test_log_axis_labels_do_not_overlap(span):
    """The cost and sensitivity pages' log axes (wall times; dr over the quick and the full
    sweeps): labels apart, and at least two of them."""
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.loglog(span, span, "o-")
    book_data.readable_log_axis(ax.xaxis)
    boxes = label_boxes(ax.xaxis)
    plt.close(fig)
    assert len(boxes) >= 2
    assert all(a.x1 < b.x0 for a, b in zip(boxes, boxes[1:])), [(b.x0, b.x1) for b in boxes]


def test_matplotlib_alone_overlaps_there():
    """What the helper is for: without it the minor labels of a short log axis touch."""
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.loglog((2.0, 30.0), (2.0, 30.0), "o-")  # wall times of the cost page, in seconds
    boxes = label_boxes(ax.xaxis)
    plt.close(fig)
    assert any(a.x1 >= b.x0 for a, b in zip(boxes, boxes[1:]))


def test_table_headers_carry_units_and_the_table_scrolls(monkeypatch):
    shown = []
    monkeypatch.setattr("IPython.display.display", lambda obj: shown.append(obj.data))
    book_data.show_table(pd.DataFrame({"dr": [0.02], "wall_seconds": [3.14159]}), digits=3)
    assert "<th>dr (m)</th>" in shown[0] and "<th>wall time (s)</th>" in shown[0] and "3.14<" in shown[0]
    assert "overflow-x: auto" in shown[0]
    with pytest.raises(KeyError, match="speed"):
        book_data.show_table(pd.DataFrame({"speed": [1.0]}))
