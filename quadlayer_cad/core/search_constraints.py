"""The max-min node search's constraints (:mod:`~quadlayer_cad.core.node_search`) at a point of the search: their
values and their Jacobian, worked out on rows of one coordinate.

A point z of the search holds the inner nodes' coordinates (x, y each), then each sliding node's distance along its
osculating circle, then t, the worst raised element. Its constraints are, in order: each constrained term of a raised
element minus t, each of a floored element minus the floor it is aimed at, then each element's thinness (its
shortest edge over its longest) minus its floor. A term is one of the six of :func:`corner_terms`: four corners'
scaled Jacobians, two opposite-edge ratios over TAPER; the least of them is the element's
:func:`~quadlayer_cad.core.smoothing.smoothing_quality`.

SLSQP asks for the constraints and their Jacobian at every step, on a few dozen elements: the cost is numpy's per
call, not the arithmetic. So the elements' corners are kept as (4, E) rows of x and of y (a corner a row, an element
a column), every index into them worked out once, and each evaluation is a few dozen whole-array operations (four to
five times fewer than on (E, 4, 2) points). The numbers are those of the (E, 4, 2) formulas, to the bit.
"""

from __future__ import annotations

import numpy as np

from .quality import corner_jacobian_rows, edge_terms
from .smoothing import TAPER

__all__ = ["SearchConstraints", "TermGradients", "corner_terms", "term_gradients", "term_rows", "quality_gradient"]

_NEXT = np.array([1, 2, 3, 0])  #: corner i + 1
_PREV = np.array([3, 0, 1, 2])  #: corner i - 1


def term_rows(length: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """The six terms (6, M) of M quads whose edges are ``length`` (4, M) long and whose corners' scaled Jacobians are
    ``corners`` (4, M): the four corners' (held to [-1, 1]), then the two opposite-edge ratios (edges 0 and 2, 1 and 3)
    over TAPER. Each is smooth where their least, the smoothing quality, is not."""
    near, far = length[:2], length[2:]
    ratio = np.minimum(near, far) / np.maximum(np.maximum(near, far), 1e-300)
    return np.concatenate([np.clip(corners, -1.0, 1.0), ratio / TAPER])


def corner_terms(length: np.ndarray, corners: np.ndarray) -> np.ndarray:
    """:func:`term_rows` of quads given as ``length`` (M, 4) and ``corners`` (M, 4): the terms (M, 6)."""
    return term_rows(length.T, corners.T).T


class TermGradients:
    """The gradients of terms ``term`` (R,) (of :func:`term_rows`) of quads ``element`` (R,) of ``count``, with
    respect to their four corner nodes, for edges given at each call: where in the edges (4 * count of them, edge k of
    quad m at k * count + m) each term reads and where in the gradient (4 * R corners, corner k of row r at k * R + r)
    it writes, worked out once (every slot it writes is distinct, so each is set, not added to)."""

    def __init__(self, element: np.ndarray, term: np.ndarray, count: int):
        self.rows = rows = len(term)
        corner = np.flatnonzero(term < 4)  # a corner c, between edges a = e_(c-1) and b = e_c
        m, c = element[corner], term[corner]
        self.a, self.b = _PREV[c] * count + m, c * count + m
        self.at_before, self.at_c, self.at_after = _PREV[c] * rows + corner, c * rows + corner, _NEXT[c] * rows + corner
        ratio = np.flatnonzero(term >= 4)  # an opposite-edge ratio: the shorter edge of the pair over the longer
        self.ratio = ratio
        self.ratio_edge = term[ratio] - 4  # edge i of the pair i, i + 2 ...
        self.ratio_i = self.ratio_edge * count + element[ratio]  # ... among all
        self.ratio_j = self.ratio_i + 2 * count

    def __call__(self, ex: np.ndarray, ey: np.ndarray, length: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The gradients' x and y parts (4, R), corner k of row r at [k, r], of quads with edges (ex, ey) (4, M), ``length``
        (4, M) long."""
        fx, fy, length = ex.ravel(), ey.ravel(), np.maximum(length, 1e-300).ravel()
        gx, gy = np.zeros(4 * self.rows), np.zeros(4 * self.rows)
        ax, ay, bx, by = fx[self.a], fy[self.a], fx[self.b], fy[self.b]
        la, lb = length[self.a], length[self.b]
        lab = la * lb
        f = (ax * by - ay * bx) / lab  # the corner's scaled Jacobian: (a x b) / (|a| |b|)
        fa, fb = f / la**2, f / lb**2
        da_x, da_y = by / lab - fa * ax, -bx / lab - fa * ay  # d f / d a
        db_x, db_y = -ay / lab - fb * bx, ax / lab - fb * by  # d f / d b
        # a = P_c - P_(c-1), b = P_(c+1) - P_c; "0.0 -" and "0.0 +": what adding to the zeros gave, to the bit (a zero's sign)
        gx[self.at_before], gy[self.at_before] = 0.0 - da_x, 0.0 - da_y
        gx[self.at_c], gy[self.at_c] = 0.0 + (da_x - db_x), 0.0 + (da_y - db_y)
        gx[self.at_after], gy[self.at_after] = 0.0 + db_x, 0.0 + db_y
        if len(self.ratio):
            i, j = self.ratio_i, self.ratio_j
            shorter = length[i] <= length[j]
            small, big = np.where(shorter, i, j), np.where(shorter, j, i)
            small_k = np.where(shorter, self.ratio_edge, self.ratio_edge + 2)
            big_k = np.where(shorter, self.ratio_edge + 2, self.ratio_edge)
            ls, lg = length[small], length[big]
            for edge, k, weight in ((small, small_k, 1.0 / lg), (big, big_k, -ls / lg**2)):  # d |e_k| / d P_(k+1) = e_k / |e_k|, / d P_k its negative
                w = weight / (TAPER * length[edge])
                g_x, g_y = w * fx[edge], w * fy[edge]
                ahead, here = _NEXT[k] * self.rows + self.ratio, k * self.rows + self.ratio
                gx[ahead], gy[ahead] = 0.0 + g_x, 0.0 + g_y
                gx[here], gy[here] = 0.0 - g_x, 0.0 - g_y
        return gx.reshape(4, self.rows), gy.reshape(4, self.rows)


def term_gradients(e: np.ndarray, length: np.ndarray, element: np.ndarray, term: np.ndarray) -> np.ndarray:
    """The gradient (R, 4, 2) of term ``term[r]`` (of :func:`corner_terms`) of quad ``element[r]`` with respect to its four
    corner nodes, for quads with edges ``e`` (M, 4, 2) ``length`` (M, 4) long."""
    gx, gy = TermGradients(element, term, len(e))(np.ascontiguousarray(e[:, :, 0].T), np.ascontiguousarray(e[:, :, 1].T), length.T)
    return np.stack([gx.T, gy.T], axis=-1)


class SearchConstraints:
    """The constraints of a search over the quads ``local`` (E, 4) (global node indices into ``nodes`` (N, 2), at the
    search's start): ``column`` (E, 4) each corner's first variable (-1: the node stays; an inner node's x, its y the
    next; from ``n`` on, a sliding node's distance, node k of ``tangents`` (k, 2) and ``bends`` (k, 2), κ times its
    left normal: it moves to P + d T + d² / 2 B). The rows: terms ``term`` (R,) of elements ``element`` (R,) (-1: that
    element's worst at each point), held to t (the first ``raised`` of them) or to ``aim`` (R,); then every element's
    thinness, held to the least of what it was and ``1 / sliver``."""

    def __init__(self, nodes: np.ndarray, local: np.ndarray, column: np.ndarray, n: int, tangents: np.ndarray, bends: np.ndarray,
                 element: np.ndarray, term: np.ndarray, aim: np.ndarray, raised: int, sliver: float):
        self.count, self.n, self.raised = len(local), n, raised
        self.element, self.term, self.aim = element, term, aim
        corners = np.asarray(local).T
        self.x0, self.y0 = nodes[:, 0][corners], nodes[:, 1][corners]  # (4, E): the corners at the start
        flat = column.T.ravel()  # (4E,): corner k of element e at k * E + e
        self.inner_slot = np.flatnonzero((flat >= 0) & (flat < n))
        self.inner_x = flat[self.inner_slot]
        self.slide_slot = np.flatnonzero(flat >= n)
        self.slide_of = flat[self.slide_slot] - n
        slide_nodes = np.full(len(tangents), -1)
        slide_nodes[self.slide_of] = corners.ravel()[self.slide_slot]
        self.slide_points = nodes[slide_nodes]  # (k, 2): where each sliding node starts
        self.tangents, self.bends = tangents, bends
        self.start = self._edges(self.x0, self.y0)  # (ex, ey, length, corners) at the start
        self.thin_floor = np.minimum(self._thinness(self.start[2])[0], 1.0 / sliver)
        self.fixed = TermGradients(element, term, self.count) if (term >= 0).all() else None  # (a small search's)
        self.read = term * self.count + element if self.fixed is not None else None  # (where the rows' terms are, then)
        # where each row's moving corners write in the Jacobian: the rows' own (row, corner) pairs, then the thinness rows'
        term_row, term_corner = np.nonzero(column[element] >= 0)
        thin_row, thin_corner = np.nonzero(column >= 0)
        self.term_writes = self._writes(term_row, term_corner, column[element][term_row, term_corner], len(element))
        self.thin_writes = self._writes(thin_row, thin_corner, column[thin_row, thin_corner], self.count)
        self.last_z, self.last = None, None

    def _writes(self, row: np.ndarray, corner: np.ndarray, at: np.ndarray, rows: int) -> tuple:
        """Where the moving corners (row, corner) of gradients (4, ``rows``) go in the Jacobian (flat, a row ``len(z)``
        long once known: kept as (row, variable)): (read, row, variable) for the inner nodes' x (y: variable + 1), then for the
        sliding ones (read, row, variable, which sliding node)."""
        inner = at < self.n
        read = corner * rows + row
        return ((read[inner], row[inner], at[inner]), (read[~inner], row[~inner], at[~inner], at[~inner] - self.n))

    def _edges(self, x: np.ndarray, y: np.ndarray) -> tuple:
        ex, ey = x[_NEXT] - x, y[_NEXT] - y
        length = np.sqrt(ex * ex + ey * ey)
        return ex, ey, length, corner_jacobian_rows(ex, ey, length)

    @staticmethod
    def _thinness(length: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Each element's shortest edge over its longest (E,), and which edges those are (E,), (E,)."""
        short, long = np.argmin(length, axis=0), np.argmax(length, axis=0)
        columns = np.arange(length.shape[1])
        return length[short, columns] / np.maximum(length[long, columns], 1e-300), short, long

    def at(self, z: np.ndarray) -> tuple:
        """(ex, ey, length, corners, terms (6, E)) of the elements at ``z`` (worked out once per point)."""
        if self.last_z is None or not np.array_equal(self.last_z, z):
            x, y = self.x0.copy(), self.y0.copy()
            x.flat[self.inner_slot], y.flat[self.inner_slot] = z[self.inner_x], z[self.inner_x + 1]
            if len(self.slide_slot):
                d = z[self.n:-1]
                half = 0.5 * d**2
                px = self.slide_points[:, 0] + d * self.tangents[:, 0] + half * self.bends[:, 0]
                py = self.slide_points[:, 1] + d * self.tangents[:, 1] + half * self.bends[:, 1]
                x.flat[self.slide_slot], y.flat[self.slide_slot] = px[self.slide_of], py[self.slide_of]
            edges = self._edges(x, y)
            self.last_z, self.last = z.copy(), (*edges, term_rows(edges[2], edges[3]))
        return self.last

    def quality(self, z: np.ndarray) -> np.ndarray:
        """Each element's smoothing quality (E,) at ``z``."""
        terms = self.at(z)[4]
        q = terms[0].copy()
        for k in range(1, 6):
            np.minimum(q, terms[k], out=q)
        return q

    def _terms(self, terms: np.ndarray) -> np.ndarray:
        """Each row's term (R,) at these ``terms`` (6, E): its own, or its element's worst."""
        return np.where(self.term < 0, np.argmin(terms[:, self.element], axis=0), self.term)

    def values(self, z: np.ndarray) -> np.ndarray:
        """The constraints (R + E,) at ``z``: >= 0 where they hold."""
        _, _, length, _, terms = self.at(z)
        read = self.read if self.read is not None else self._terms(terms) * self.count + self.element
        out = terms.ravel()[read] - self.aim
        out[:self.raised] -= z[-1]
        return np.concatenate([out, self._thinness(length)[0] - self.thin_floor])

    def jacobian(self, z: np.ndarray) -> np.ndarray:
        """The constraints' derivatives (R + E, len(z)) at ``z``: the chain rule through each element's corners."""
        ex, ey, length, _, terms = self.at(z)
        gradients = self.fixed if self.fixed is not None else TermGradients(self.element, self._terms(terms), self.count)
        rows = len(self.element)
        out = np.zeros((rows + self.count, len(z)))
        direction = self.tangents + z[self.n:-1, None] * self.bends  # (k, 2): d P / d (distance along), on the circle
        self._write(out, gradients(ex, ey, length), self.term_writes, 0, direction)
        out[:self.raised, -1] = -1.0
        self._write(out, self._thinness_gradients(ex, ey, length), self.thin_writes, rows, direction)
        return out

    def _thinness_gradients(self, ex: np.ndarray, ey: np.ndarray, length: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The gradients' x and y parts (4, E) of each element's thinness, through its shortest edge's end nodes and its
        longest's."""
        _, short, long = self._thinness(length)
        columns = np.arange(self.count)
        ls, lg = length[short, columns], np.maximum(length[long, columns], 1e-300)
        gx, gy = np.zeros(4 * self.count), np.zeros(4 * self.count)
        fx, fy, flat = ex.ravel(), ey.ravel(), length.ravel()
        for edge, weight in ((short, 1.0 / lg), (long, -ls / lg**2)):  # (each element once per statement: += adds)
            at = edge * self.count + columns
            w = weight / np.maximum(flat[at], 1e-300)
            g_x, g_y = w * fx[at], w * fy[at]
            ahead = _NEXT[edge] * self.count + columns
            gx[ahead] += g_x
            gy[ahead] += g_y
            gx[at] -= g_x
            gy[at] -= g_y
        return gx, gy

    @staticmethod
    def _write(out: np.ndarray, gradients: tuple, writes: tuple, first: int, direction: np.ndarray) -> None:
        """The moving corners' gradients (x and y parts, flat or (4, rows)) into ``out``'s rows from ``first`` on."""
        gx, gy = (g.ravel() for g in gradients)
        (read, row, at), (read_s, row_s, at_s, which) = writes
        out[first + row, at] = gx[read]
        out[first + row, at + 1] = gy[read]
        if len(read_s):
            out[first + row_s, at_s] = np.einsum("ij,ij->i", np.stack([gx[read_s], gy[read_s]], axis=1), direction[which])


def quality_gradient(nodes: np.ndarray, quads: np.ndarray) -> np.ndarray:
    """The gradient (M, 4, 2) of :func:`~quadlayer_cad.core.smoothing.smoothing_quality` of each quad with respect
    to its four corner nodes: that of its worst term (:func:`corner_terms`: a corner's scaled Jacobian
    (e_(i-1) x e_i) / (|e_(i-1)| |e_i|), or, where the quad tapers, an opposite-edge ratio / TAPER)."""
    e, length, corners = edge_terms(nodes, quads)
    return term_gradients(e, length, np.arange(len(quads)), np.argmin(corner_terms(length, corners), axis=1))
