"""Shortest paths over the water on a grid: the channel's centreline (a path that keeps to the middle)
and transits round islands (the shortest way on the water) are both Dijkstra over 8-connected cells."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

NEIGHBOURS = ((0, 1), (1, 0), (1, 1), (1, -1))  # each undirected 8-neighbour step once


@dataclass(frozen=True)
class WaterCells:
    """The cells of a raster that are water: their rows, columns and centres (metres)."""

    mask: np.ndarray  # (rows, cols) uint8, 1 = water
    rows: np.ndarray
    cols: np.ndarray
    centres: np.ndarray  # (n, 2)

    def __len__(self) -> int:
        return len(self.rows)


def water_cells(area, x0: float, y1: float, shape: tuple[int, int], res: float) -> WaterCells:
    """The cells of a (rows, cols) grid of `res` metres from its top-left corner (x0, y1) whose centres
    lie in `area` (rasterio's rasterize)."""
    from rasterio.features import rasterize
    from rasterio.transform import from_origin

    mask = rasterize([area], out_shape=shape, transform=from_origin(x0, y1, res, res), fill=0, default_value=1,
                     dtype="uint8")
    rr, cc = np.nonzero(mask)
    centres = np.column_stack([x0 + (cc + 0.5) * res, y1 - (rr + 0.5) * res])
    return WaterCells(mask=mask, rows=rr, cols=cc, centres=centres)


def shortest_cell_path(cells: WaterCells, a, b, cell_cost: np.ndarray | None = None) -> np.ndarray | None:
    """Indices of the cells (into cells.centres) on the least-cost 8-connected path from the cell nearest
    to `a` to the one nearest to `b`; None when the water does not join them. A step costs its length
    times the mean of its two cells' costs (1 without `cell_cost`)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra
    from scipy.spatial import cKDTree

    n = len(cells)
    if n < 2:
        return None
    rows, cols = cells.mask.shape
    ids = np.full(cells.mask.shape, -1, dtype=np.int64)
    ids[cells.rows, cells.cols] = np.arange(n)
    cost = np.ones(n) if cell_cost is None else np.asarray(cell_cost, float)
    src, dst, weight = [], [], []
    for dr, dc in NEIGHBOURS:
        r2, c2 = cells.rows + dr, cells.cols + dc
        inside = (r2 < rows) & (c2 >= 0) & (c2 < cols)
        here, there = ids[cells.rows[inside], cells.cols[inside]], ids[r2[inside], c2[inside]]
        keep = there >= 0
        src.append(here[keep])
        dst.append(there[keep])
        weight.append(np.hypot(dr, dc) * 0.5 * (cost[here[keep]] + cost[there[keep]]))
    graph = coo_matrix((np.concatenate(weight), (np.concatenate(src), np.concatenate(dst))), shape=(n, n)).tocsr()
    tree = cKDTree(cells.centres)
    start, end = int(tree.query(a)[1]), int(tree.query(b)[1])
    _, pred = dijkstra(graph, directed=False, indices=start, return_predecessors=True)
    if start != end and pred[end] < 0:
        return None
    chain = [end]
    while chain[-1] != start:
        chain.append(int(pred[chain[-1]]))
    return np.asarray(chain[::-1])
