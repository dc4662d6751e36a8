"""One-dimensional bubble packing on a curve (paper §5).

Bubbles of diameter d(s) sit on a :class:`Curve` at parameters s_i. Neighbours
i, i+1 at chord distance l push or pull with the cubic spring of the paper,

    f(w) = k (1.25 w³ − 2.375 w² + 1.125),  0 <= w <= 1.5;  0 beyond,
    w = l / l0,  l0 = (d_i + d_{i+1}) / 2,

and every bubble obeys m ẍ + c ẋ = f. The motion is constrained to the curve
as in paper §5.3: a Cartesian step Δx becomes Δs = (Δx · C') / |C'|².
Displacements are measured in local diameters, so one time step and one damping
suit a curve whose d(s) varies by orders of magnitude.

Population control (paper §5.2) runs every few steps: the number of diameters
that fit between the bubbles, Σ w, is compared with the number of gaps; bubbles
are added in the most stretched gaps or removed where neighbours overlap most.
In 1D a bubble meets only its two neighbours, so a step is O(n) numpy work.

The initial guess equidistributes ∫ ds / d(s), so the simulation only settles.
The end bubbles are pinned at s = 0 and s = 1; on a closed curve the packing is
periodic, with bubble 0 pinned at s = 0 or (``pinned=False``, as for a ring) none.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Callable

import numpy as np

from ..errors import SizeFieldError, TooManyElementsError
from .curve import Curve, merged_parameters
from .grid import even_grid
from .planar import next_rows, norms, previous_rows, units

__all__ = ["Integrator", "BubbleSettings", "BubblePacking", "pack_bubbles", "spring_force", "initial_guess"]

_EVEN_257 = np.linspace(0.0, 1.0, 257)  #: the even part of the initial guess's grid

DiameterFunction = Callable[[np.ndarray], np.ndarray]
"""d(s): curve parameters (n,) -> bubble diameters (n,)."""


class Integrator(Enum):
    EULER = "euler"  #: semi-implicit Euler
    RK4 = "rk4"  #: classical 4th-order Runge-Kutta


@dataclass(frozen=True)
class BubbleSettings:
    """Constants of the bubble dynamics and of the stopping rule."""

    spring: float = 1.0  #: k of the cubic spring
    mass: float = 1.0  #: m
    damping: float = 2.5  #: c
    time_step: float = 0.5
    integrator: Integrator = Integrator.EULER
    max_iterations: int = 200
    force_tolerance: float = 2e-3  #: stop when max |f| / k is below this ...
    velocity_tolerance: float = 2e-3  #: ... and max |v| (diameters per time) too
    population_every: int = 5  #: steps between population checks
    equalise_sweeps: int = 4  #: re-spacings by Σ w before the dynamics start (0: none, as in the paper)
    max_bubbles: int = 5_000_000


@dataclass(frozen=True)
class BubblePacking:
    """The settled bubbles: parameters s (n,) ascending, centres (n, 2), diameters (n,)."""

    s: np.ndarray
    points: np.ndarray
    diameters: np.ndarray
    iterations: int
    converged: bool


def spring_force(w: np.ndarray, k: float = 1.0) -> np.ndarray:
    """The paper's cubic inter-bubble force for distance ratios w (n,) -> (n,); > 0 repels."""
    f = k * (1.25 * w**3 - 2.375 * w**2 + 1.125)
    return np.where((w >= 0.0) & (w <= 1.5), f, 0.0)


def _checked_diameters(diameter: DiameterFunction, s: np.ndarray) -> np.ndarray:
    d = np.asarray(diameter(s), dtype=float).reshape(-1)
    if d.shape != s.shape:
        raise SizeFieldError(f"the size field returned {d.shape[0]} values for {s.shape[0]} points")
    bad = ~np.isfinite(d) | (d <= 0)
    if bad.any():
        i = int(np.argmax(bad))
        raise SizeFieldError(
            f"the element length must be positive and finite; got {float(d[i])!r} at curve parameter s={s[i]:.6g}"
        )
    return d


def initial_guess(curve: Curve, diameter: DiameterFunction, max_bubbles: int = 5_000_000) -> np.ndarray:
    """Parameters (n,) that equidistribute ∫ ds / d(s): the packing's starting point."""
    features = curve.sample_parameters()
    grid = merged_parameters(features[:: max(1, len(features) // 4096)], _EVEN_257)

    def counts(grid):
        density = curve.length / _checked_diameters(diameter, grid)
        return 0.5 * (density[1:] + density[:-1]) * (grid[1:] - grid[:-1])

    steps = counts(grid)
    for _ in range(12):
        coarse = steps > 0.5
        if not coarse.any() or len(grid) > 4 * max_bubbles:
            break
        grid = np.sort(np.concatenate([grid, 0.5 * (grid[1:] + grid[:-1])[coarse]]))
        steps = counts(grid)
    cumulative = np.concatenate([[0.0], steps.cumsum()])
    total = cumulative[-1]
    if total > max_bubbles:
        raise TooManyElementsError(
            f"the element length is so small that {total:.3g} bubbles would be needed on a curve of "
            f"length {curve.length:.6g}; the cap is {max_bubbles}"
        )
    gaps = max(1, int(round(total)))
    return np.interp(even_grid(0.0, total, gaps + 1), cumulative, grid)


class _Packer:
    """State of one packing: parameters, tangential velocities, and the force evaluation."""

    def __init__(self, curve: Curve, diameter: DiameterFunction, settings: BubbleSettings, periodic: bool, pinned: bool = True):
        self.curve, self.diameter, self.settings, self.periodic = curve, diameter, settings, periodic
        self.pinned = pinned or not periodic  # an open curve's end bubbles always stay at its ends
        self._last = (None, None)
        self._last_forces = (None, None)

    def gaps(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Points (n, 2), diameters (n,), neighbour vectors (g, 2) and ratios w (g,).

        The last result is kept: asking again for the same array ``s`` costs nothing.
        """
        if self._last[0] is s:
            return self._last[1]
        result = self._gaps(s)
        self._last = (s, result)
        return result

    def _gaps(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        x = self.curve.point(s)
        d = _checked_diameters(self.diameter, s)
        if self.periodic:
            delta = next_rows(x) - x
            l0 = 0.5 * (d + next_rows(d))
        else:
            delta = x[1:] - x[:-1]
            l0 = 0.5 * (d[1:] + d[:-1])
        return x, d, delta, norms(delta) / l0

    def forces(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Tangential force (n,) on each bubble (free ones only), diameters (n,) and speeds |C'| (n,).

        Kept like :meth:`gaps`: the force that decided a step is not computed again to take it.
        """
        if self._last_forces[0] is s:
            return self._last_forces[1]
        result = self._forces(s)
        self._last_forces = (s, result)
        return result

    def _forces(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        _, d, delta, w = self.gaps(s)
        unit = units(delta)
        pair = spring_force(w, self.settings.spring)[:, None] * unit  # force on the later bubble
        total = np.zeros((len(s), 2))
        if self.periodic:
            total = previous_rows(pair) - pair
        else:
            total[1:] += pair
            total[:-1] -= pair
        t = self.curve.tangent(s)
        speed = np.maximum(norms(t), 1e-300)
        f = np.einsum("ij,ij->i", total, t) / speed
        if self.pinned:
            f[0] = 0.0
        if not self.periodic:
            f[-1] = 0.0
        return f, d, speed

    def advance(self, s: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One time step: new (s, v) and the force before the step."""
        st = self.settings
        dt, m, c = st.time_step, st.mass, st.damping

        def rates(s_, v_):
            f_, d_, speed_ = self.forces(s_)
            return v_ * d_ / speed_, (f_ - c * v_) / m, f_

        if st.integrator is Integrator.RK4:
            k1s, k1v, f = rates(s, v)
            k2s, k2v, _ = rates(self._wrap(s + 0.5 * dt * k1s), v + 0.5 * dt * k1v)
            k3s, k3v, _ = rates(self._wrap(s + 0.5 * dt * k2s), v + 0.5 * dt * k2v)
            k4s, k4v, _ = rates(self._wrap(s + dt * k3s), v + dt * k3v)
            v_new = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
            ds = dt / 6 * (k1s + 2 * k2s + 2 * k3s + k4s)
        else:
            f, d, speed = self.forces(s)
            v_new = v + dt * (f - c * v) / m
            ds = dt * v_new * d / speed
        if self.pinned:
            v_new[0] = 0.0
            ds[0] = 0.0
        if not self.periodic:
            v_new[-1] = 0.0
            ds[-1] = 0.0
        return self._order(s, ds, v_new) + (f,)

    def _wrap(self, s: np.ndarray) -> np.ndarray:
        return np.mod(s, 1.0) if self.periodic else np.minimum(np.maximum(s, 0.0), 1.0)

    def _order(self, s, ds, v):
        """Apply a step without letting a bubble pass its neighbour (at most 40 % of a gap)."""
        if self.periodic:
            gap = np.diff(np.concatenate([s, [s[0] + 1.0]]))
            back = previous_rows(gap)
        else:
            step = s[1:] - s[:-1]
            gap = np.concatenate([step, [np.inf]])
            back = np.concatenate([[np.inf], step])
        ds = np.minimum(np.maximum(ds, -0.4 * back), 0.4 * gap)
        s = self._wrap(s + ds)
        if not self.pinned and (s[1:] < s[:-1]).any():  # a free bubble went round past s = 0: keep them in order
            order = np.argsort(s, kind="stable")
            s, v = s[order], v[order]
        return s, v

    def control_population(self, s: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
        """Match the number of gaps to the number of diameters that fit, Σ w.

        When Σ w and the gap count differ by more than 0.75 (the hysteresis keeps
        a packing whose ideal count is a half-integer from flickering), or a gap
        is wider than the force's reach (w > 1.5), the bubbles are re-spaced so
        that every gap gets an equal share of Σ w: bubbles are thereby added in
        under-populated and removed from over-populated regions at once, and the
        dynamics only have to settle what is left. Returns (s, v, bubbles added
        or removed, or 1 for a re-spacing).
        """
        _, _, _, w = self.gaps(s)
        excess = float(w.sum()) - len(w)
        if abs(excess) <= 0.75 and w.max() <= 1.5:
            return s, v, 0
        gaps = max(1, len(w) + int(np.round(excess))) if abs(excess) > 0.75 else len(w)
        new = self.respaced(s, w, gaps)
        return new, np.zeros(len(new)), max(abs(len(new) - len(s)), 1)

    def respaced(self, s: np.ndarray, w: np.ndarray, gaps: int) -> np.ndarray:
        """Parameters with ``gaps`` gaps, each an equal share of Σ w (ends kept)."""
        total = float(w.sum())
        measure = np.concatenate([[0.0], w.cumsum()])
        knots = np.concatenate([s, [s[0] + 1.0]]) if self.periodic else s
        new = np.interp(even_grid(0.0, total, gaps + 1), measure, knots)
        new = new[:-1] if self.periodic else new
        new[0] = s[0]
        if not self.periodic:
            new[-1] = s[-1]
        return self._wrap(new)

    def equalised(self, s: np.ndarray, sweeps: int) -> np.ndarray:
        """Re-space (keeping the count) until the ratios w are equal to the force tolerance.

        Equal w is the dynamics' equilibrium (each bubble's two springs balance), and
        re-spacing by Σ w reaches it in a few sweeps where damped motion takes tens of
        steps; the dynamics then only confirm it.
        """
        for _ in range(sweeps):
            w = self.gaps(s)[3]
            if len(w) == 0 or w.max() - w.min() < self.settings.force_tolerance:
                break
            s = self.respaced(s, w, len(w))
        return s


def pack_bubbles(
    curve: Curve,
    diameter: DiameterFunction,
    settings: BubbleSettings = BubbleSettings(),
    periodic: bool | None = None,
    initial: np.ndarray | None = None,
    pinned: bool = True,
) -> BubblePacking:
    """Pack bubbles of diameters ``diameter(s)`` on ``curve`` and let them settle.

    ``initial`` (n,) ascending parameters replace the equidistributed start
    (population control then fixes a wrong count). Returns the settled :class:`BubblePacking`; at least two bubbles (the ends)
    on an open curve. On a closed curve bubble 0 stays at its start unless ``pinned`` is False (then none
    does: no bubble marks where the curve closes). Raises :class:`SizeFieldError` for d <= 0, NaN or inf, or
    when more than ``settings.max_bubbles`` bubbles would be needed.
    """
    periodic = curve.closed if periodic is None else periodic
    if initial is None:
        s = initial_guess(curve, diameter, settings.max_bubbles)
    else:
        s = merged_parameters(np.asarray(initial, dtype=float).clip(0.0, 1.0))
        if not periodic:
            s = merged_parameters(np.array([0.0]), s, np.array([1.0]))
    if periodic and s[-1] >= 1.0:
        s = s[:-1]
    packer = _Packer(curve, diameter, settings, periodic, pinned)
    s = packer.equalised(s, settings.equalise_sweeps)
    v = np.zeros_like(s)
    tol_f = settings.force_tolerance * settings.spring
    converged = False
    iteration = 0
    while True:  # settled is judged where the bubbles are, before a step: a settled start takes none
        f = packer.forces(s)[0]
        settled = np.abs(f).max(initial=0.0) < tol_f and np.abs(v).max(initial=0.0) < settings.velocity_tolerance
        if settled or (iteration > 0 and iteration % settings.population_every == 0):
            s, v, change = packer.control_population(s, v)
            if len(s) > settings.max_bubbles:
                raise SizeFieldError(f"bubble packing needs more than {settings.max_bubbles} bubbles")
            if settled and change == 0:
                converged = True
                break
        if iteration == settings.max_iterations:
            break
        iteration += 1
        s, v, _ = packer.advance(s, v)
    points, diameters, _, _ = packer.gaps(s)
    return BubblePacking(s, points, diameters, iteration, converged)
