"""Plots a person reads: the legend at one place outside the axes and naming overlaps, numbers that do not
collide, SVG input kept y-down (intersect and arrange), what the figure shows checked on the figure itself."""
from __future__ import annotations

import random

import pytest

pytest.importorskip("matplotlib")

from certify import RationalBezier, arrange, intersect  # noqa: E402
from certify.cli import main  # noqa: E402


@pytest.fixture()
def figures(monkeypatch):
    """The figures the plot functions would write, kept open for inspection (nothing is written)."""
    import certify.arrangement.plot as aplot
    import certify.intersection.plot as iplot

    kept = []

    def keep(fig, path, dpi):
        fig.canvas.draw()
        kept.append(fig)

    monkeypatch.setattr(iplot, "save", keep)
    monkeypatch.setattr(aplot, "save", keep)
    yield kept
    import matplotlib.pyplot as plt

    for f in kept:
        plt.close(f)


def _legend_outside(fig, ax) -> None:
    legend = ax.get_legend()
    assert legend is not None
    r = fig.canvas.get_renderer()
    box, frame = legend.get_window_extent(r), ax.get_window_extent(r)
    # a fixed place outside the axes: right of them or below them, never over the data
    assert box.x0 >= frame.x1 - 1 or box.y1 <= frame.y0 + 1, (box, frame)


def _texts_do_not_overlap(fig, ax) -> int:
    r = fig.canvas.get_renderer()
    boxes = [t.get_window_extent(r) for t in ax.texts]
    for i, a in enumerate(boxes):
        for b in boxes[:i]:
            overlap_w = min(a.x1, b.x1) - max(a.x0, b.x0)
            overlap_h = min(a.y1, b.y1) - max(a.y0, b.y0)
            assert overlap_w <= 1.0 or overlap_h <= 1.0, (a, b)
    return len(boxes)


def _lines(n: int, seed: int) -> list:
    rnd = random.Random(seed)
    return [RationalBezier([[rnd.randint(0, 100), rnd.randint(0, 100)], [rnd.randint(0, 100), rnd.randint(0, 100)]])
            for _ in range(n)]


def test_arrangement_plot_legend_labels_overlaps(figures, tmp_path):
    from certify.arrangement.plot import plot

    curves = _lines(14, 3) + [RationalBezier([[0, 50], [60, 50]]), RationalBezier([[30, 50], [90, 50]])]
    result = arrange(curves)
    assert result.overlaps and len(result.crossings) > 20
    plot(result, str(tmp_path / "a.png"))
    fig = figures[-1]
    ax = fig.axes[0]
    _legend_outside(fig, ax)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any("overlap" in t for t in labels), labels
    assert any("unique" in t for t in labels), labels
    shown = _texts_do_not_overlap(fig, ax)
    assert 0 < shown <= len(result.crossings)
    if shown < len(result.crossings):
        assert f"numbers shown for {shown} of {len(result.crossings)}" in ax.get_title()
    assert not ax.yaxis_inverted()


def test_arrangement_plot_keeps_svg_y_down(figures, tmp_path):
    svg = tmp_path / "d.svg"
    svg.write_text('<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 L 10 10"/><path d="M 0 10 L 10 0"/></svg>')
    assert main(["arrange", str(svg), "--plot", str(tmp_path / "p.png")]) == 0
    ax = figures[-1].axes[0]
    assert ax.yaxis_inverted() and "y down" in ax.get_title()
    j = tmp_path / "d.json"
    j.write_text('{"curves": [{"points": [[0, 0], [10, 10]]}, {"points": [[0, 10], [10, 0]]}]}')
    assert main(["arrange", str(j), "--plot", str(tmp_path / "p.png")]) == 0
    assert not figures[-1].axes[0].yaxis_inverted()


def test_intersection_plot_svg_y_down_and_legend(figures, tmp_path):
    svg = tmp_path / "d.svg"
    svg.write_text('<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 C 3 9 6 -9 9 0"/>'
                   '<path d="M 0 1 L 9 -1"/></svg>')
    assert main(["intersect", f"{svg}#0", f"{svg}#1", "--plot", str(tmp_path / "p.png")]) == 0
    fig = figures[-1]
    ax = fig.axes[0]
    assert ax.yaxis_inverted()
    _legend_outside(fig, ax)
    _texts_do_not_overlap(fig, ax)


def test_intersection_plot_overlap_in_legend_once(figures, tmp_path):
    from certify.intersection.plot import plot

    a = RationalBezier([[0, 0], [2, 2], [4, 0]])
    b = a.restrict(0, "1/2")  # the first half of a: an overlap
    result = intersect(a, b)
    assert result.overlaps
    plot(a, b, result, str(tmp_path / "p.png"))
    ax = figures[-1].axes[0]
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert sum("overlap" in t for t in labels) == 1, labels
