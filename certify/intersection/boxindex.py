"""A grid index of parameter boxes (t0, t1, s0, s1): the stored boxes that may meet a query box, without a
scan of all of them.

Cells are the squares of side 2^-LEVEL. A box is filed under every cell its closed ranges touch (cell
index floor(x 2^LEVEL), exact in floats: a product by a power of two), or in a short list of wide boxes when
it spans more than MAX_SPAN cells on an axis (or is not finite). Two closed boxes that meet have a common
point, which lies in a cell both are filed under; so :meth:`BoxIndex.near` returns every stored box that
meets the query (and perhaps some that do not): callers apply their own test to each. Nothing is decided
here.
"""
from __future__ import annotations

from math import floor

LEVEL = 16
MAX_SPAN = 4  # cells per axis before a box is kept in the list of wide boxes


class BoxIndex:
    """Boxes under integer keys; :meth:`near` lists the keys of those that may meet a box, in key order."""

    __slots__ = ("_scale", "_cells", "_wide", "_where")

    def __init__(self, level: int = LEVEL):
        self._scale = 2.0 ** level
        self._cells: dict = {}
        self._wide: set = set()
        self._where: dict = {}  # key -> its cells, or None when wide

    def _span(self, box) -> list | None:
        sc = self._scale
        try:
            a, b, c, d = floor(box[0] * sc), floor(box[1] * sc), floor(box[2] * sc), floor(box[3] * sc)
        except (OverflowError, ValueError):  # an infinite or NaN end
            return None
        if b - a >= MAX_SPAN or d - c >= MAX_SPAN:
            return None
        return [(i, j) for i in range(a, b + 1) for j in range(c, d + 1)]

    def add(self, key: int, box) -> None:
        """File ``box`` under ``key`` (replacing the key's earlier box)."""
        if key in self._where:
            self.remove(key)
        cells = self._span(box)
        self._where[key] = cells
        if cells is None:
            self._wide.add(key)
            return
        for c in cells:
            self._cells.setdefault(c, []).append(key)

    def remove(self, key: int) -> None:
        cells = self._where.pop(key)
        if cells is None:
            self._wide.discard(key)
            return
        for c in cells:
            got = self._cells[c]
            got.remove(key)
            if not got:
                del self._cells[c]

    def near(self, box) -> list:
        """The keys of every stored box that may meet ``box`` (closed), sorted."""
        cells = self._span(box)
        if cells is None:
            return sorted(self._where)
        out = set(self._wide)
        for c in cells:
            got = self._cells.get(c)
            if got:
                out.update(got)
        return sorted(out)

    def __len__(self) -> int:
        return len(self._where)


class Boxes:
    """A list of boxes (t0, t1, s0, s1) with an index: :meth:`containing` finds one holding a rectangle."""

    __slots__ = ("_boxes", "_index")

    def __init__(self, boxes=()):
        self._boxes: list = []
        self._index = BoxIndex()
        self.extend(boxes)

    def append(self, box) -> None:
        self._index.add(len(self._boxes), box)
        self._boxes.append(tuple(box))

    def extend(self, boxes) -> None:
        for b in boxes:
            self.append(b)

    def __iadd__(self, boxes):
        self.extend(boxes)
        return self

    def __iter__(self):
        return iter(self._boxes)

    def __len__(self) -> int:
        return len(self._boxes)

    def __getitem__(self, k):
        return self._boxes[k]

    def containing(self, t0: float, t1: float, s0: float, s1: float) -> bool:
        """Some box contains the rectangle [t0, t1] x [s0, s1]."""
        boxes = self._boxes
        for k in self._index.near((t0, t1, s0, s1)):
            b = boxes[k]
            if b[0] <= t0 and t1 <= b[1] and b[2] <= s0 and s1 <= b[3]:
                return True
        return False
