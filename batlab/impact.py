"""The ball's blow and the bat's answer: forces, modal amplitudes and the sting (Eqs. 12-20).

The ball pushes on the bat for a contact time tau with a force that is parabolic in time (Eq. 12)
and spread over five slices around the impact point (Eq. 13). Writing the motion as a sum over normal
modes, ``x(t) = sum_q A_q(t) Psi_q`` (Eq. 14), each modal amplitude obeys
``A_q'' = -omega_q^2 A_q + f_q(t)`` (Eq. 17), solved by the Duhamel integral (Eq. 19) and, after
contact, by the paper's closed form (Eq. 20).

Sign convention (shared with :mod:`batlab.recoil`): y is the transverse direction of the swing; the
bat swings toward the pitcher, who stands at +y; the ball comes from +y. ``impulse`` is the impulse
p0 the ball gives the bat along +y, so a real hit has ``impulse = m (v_i - v') < 0`` (the ball pushes
the bat back toward the catcher). Per-unit results use ``impulse = 1`` (the default).

How the amplitudes are computed (all closed forms, any t before, during or after contact):

* For a mode with kernel ``h(u) = exp(-r u) sin(omega_d u)/omega_d = Im[exp(lambda u)]/omega_d``,
  ``lambda = -r + i omega_d``, the Duhamel integral is ``A_q(t) = f_q Im[I(t)]/omega_d`` with the
  complex convolution ``I(t) = int_0^min(t, tau) g(s) exp(lambda (t - s)) ds`` of the pulse g (per
  unit impulse). After contact ``I(t) = exp(lambda (t - tau)) I(tau)``; during contact, for the
  parabolic pulse g(s) = (6/tau^3) s (tau - s),
  ``I(t) = 6 u^2 phi_2(lambda t) - 12 u^3 phi_3(lambda t)``, u = t/tau, with the entire functions
  ``phi_k(x) = sum_n x^n/(n + k)!`` of exponential integrators. They are summed as a Taylor series
  for abs(x) < 2 and by the recurrence ``phi_{k+1} = (phi_k - 1/k!)/x`` from ``phi_0 = e^x`` beyond,
  so nothing cancels when omega tau is small. The rate is ``A_q' = f_q Im[lambda I(t)]/omega_d``.
  The half-sine pulse has a closed form of the same kind; any other pulse (a callable) is sampled
  once on a composite Gauss-Legendre grid over [0, tau] and integrated from those samples for every
  time asked (whole panels accumulated, the last part of a panel through the pulse's interpolant).
* Undamped (Q = inf) this is Eq. (19) with lambda = i omega; for t >= tau it equals the paper's
  Eq. (20), leading minus sign included (re-derived with sympy in chapter 6 of the book, "The impact").
* Rigid modes (omega = 0, the first two of a free bat) take the limit: ``A_q'(t) = f_q G(t)`` and
  ``A_q(t) = f_q D(t)`` with G the impulse delivered so far and D its time integral, so the bat
  translates and turns as a free rigid body (D = t - tau/2 after contact for either named pulse).

Damping (the paper's Q ~ 10; Q = inf for none). Two choices, each with two readings of the rate:

* ``damping="modal"`` (default): each mode solves ``A'' + 2 r A' + omega^2 A = f_q(t)``; the energy
  of every mode then only decreases. Needs underdamped modes, r < omega.
* ``damping="envelope"`` (the paper): the undamped A_q(t) multiplied by exp(-r t). This solves no
  damped equation of motion; its energy falls overall but may rise briefly (by less than 2 r/omega).
* ``decay_rate="omega/2Q"`` (default, the usual Q: zeta = 1/(2Q)) or ``"omega/Q"`` (the OCR reading
  of the paper's factor, e^{-omega t/10} for Q = 10).

Modal truncation is not causal: a sum over the lowest modes moves the knob the moment the ball
lands, where the complete sum (all 2N modes) stays still until the fastest wave, sqrt(Y/rho), could
arrive. :func:`arrival_time` measures when the disturbance reaches a point; check it against the
number of modes (the consistent scheme gives all 2N).

Paper scheme: its stiffness is not symmetric, so a slice force f_i drives mode q through the LEFT
eigenvector, ``f_q = sum_i W_q,i f_i`` with ``W_p^T M Psi_q = delta_pq``; W's zeros are not the
displacement nodes of Psi. For the consistent (symmetric) scheme W = Psi.

Bending (for the breaking question): at face j between slices j and j+1 the bending moment is
``M_j = Y I_j (phi_{j+1} - phi_j)/dz`` and the longitudinal strain of the surface fibre on the
pitcher's side (+y) is ``eps_j = R_j (phi_{j+1} - phi_j)/dz`` (pure bending has phi = -dy/dz, so
eps > 0 when the bat bends concave toward the catcher); the catcher's side carries -eps_j.

===========  ===========================  ===============  ==========
symbol       name                         unit             paper
===========  ===========================  ===============  ==========
tau          ``contact_time``             s                Eq. (12)
p0           ``impulse``                  N s              Eq. (12)
f(t)/p0      ``parabolic_pulse``          1/s              Eq. (12)
(9-k^2)/35   ``spatial_weights``          -                Eq. (13)
A_q          ``amplitudes``               m sqrt(kg)       Eq. (14)
f_q          ``modal_forces`` (x g(t))    N s/sqrt(kg)     Eq. (18)
omega_q      ``angular_frequencies``      rad/s            Eq. (17)
Q            ``q_factor``                 -                Sec. IV
r_q          ``decay_rates``              1/s              Sec. IV
M_j          ``bending_moment``           N m              Eq. (7)
a            ``elastic_admittance``       (m/s)/(N s)      Eq. (26)
===========  ===========================  ===============  ==========
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import numpy as np

from . import _validate as check
from ._deprecation import renamed_attribute, renamed_keywords
from .modes import NormalModes

__all__ = [
    "DAMPING", "DECAY_RATES", "PULSES", "SPREADS", "parabolic_pulse", "half_sine_pulse",
    "spatial_weights", "impact", "ImpactResponse", "elastic_admittance", "BreakingPoint",
    "breaking_point", "arrival_time", "STING_WINDOW",
]

DAMPING = ("modal", "envelope")
DECAY_RATES = ("omega/2Q", "omega/Q")
PULSES = ("parabolic", "half-sine")
SPREADS = ("five-slice", "point")

#: The time window of the paper's Figs. 4-5 and of the handle claim, s.
STING_WINDOW = (0.0, 6e-3)

_FIVE_SLICE = check.frozen(np.array([5.0, 8.0, 9.0, 8.0, 5.0]) / 35.0)  # (9 - k^2)/35, Eq. (13)
_SERIES_RADIUS = 2.0  # |x| below which phi_k(x) is summed as a Taylor series
_SERIES_TERMS = 26  # 2^27/(27)! ~ 1e-20: the series is exact to round-off inside the radius
#: 1/k! for k = 0 ... 40 (each math.factorial's, rounded once): the phi recurrence's and the
#: series' of phi_0 ... phi_14.
_INVERSE_FACTORIALS = check.frozen(np.array([1.0 / math.factorial(k) for k in range(41)]))
_GAUSS_NODES, _GAUSS_WEIGHTS = map(check.frozen, np.polynomial.legendre.leggauss(8))
#: Legendre coefficients of the degree-7 interpolant through values at the 8 Gauss nodes.
_LEGENDRE_FROM_NODES = check.frozen(np.linalg.inv(np.polynomial.legendre.legvander(_GAUSS_NODES, 7)))
_PULSE_TOLERANCE = 1e-3  # |integral - 1| allowed for a user pulse

Pulse = Callable[[np.ndarray, float], np.ndarray]


# ------------------------------------------------------------------------------- force in time
@renamed_keywords(duration="contact_time")
def parabolic_pulse(t, contact_time: float) -> np.ndarray:
    """The paper's force history per unit impulse, f(t)/p0 = (6/tau^3) t (tau - t) (Eq. 12).

    Parameters
    ----------
    t : float or array_like
        Time since first contact, s.
    contact_time : float
        Contact time tau, s, positive.

    Returns
    -------
    ndarray
        f(t)/p0 in 1/s, the shape of ``t``; zero before contact and after tau. Its integral is 1.

    Notes
    -----
    Eq. (12): f(t) = p0 (6/tau^3) t (tau - t) for 0 <= t <= tau, zero otherwise; int f dt = p0.

    References
    ----------
    L. L. Van Zandt, Am. J. Phys. 60, 172 (1992), Eq. (12).

    Examples
    --------
    >>> from batlab.impact import parabolic_pulse
    >>> print(float(parabolic_pulse(0.75e-3, 1.5e-3)))      # peak 1.5/tau
    1000.0
    """
    tau = check.positive_float("contact_time", contact_time, "s")  # tau in Eq. (12)
    t = _times(t)
    inside = (t >= 0.0) & (t <= tau)
    return np.where(inside, 6.0 / tau**3 * t * (tau - t), 0.0)


@renamed_keywords(duration="contact_time")
def half_sine_pulse(t, contact_time: float) -> np.ndarray:
    """A half-sine force history per unit impulse, (pi/(2 tau)) sin(pi t/tau) on [0, tau].

    Parameters
    ----------
    t : float or array_like
        Time since first contact, s.
    contact_time : float
        Contact time tau, s, positive.

    Returns
    -------
    ndarray
        f(t)/p0 in 1/s, the shape of ``t``; zero outside [0, tau]; unit integral.

    Notes
    -----
    An alternative to Eq. (12) with the same impulse and duration (a Hertzian contact is closer to
    a half sine than to a parabola).

    Examples
    --------
    >>> from batlab.impact import half_sine_pulse
    >>> print(round(float(half_sine_pulse(0.75e-3, 1.5e-3)), 2))   # peak pi/(2 tau)
    1047.2
    """
    tau = check.positive_float("contact_time", contact_time, "s")  # tau in Eq. (12)
    t = _times(t)
    inside = (t >= 0.0) & (t <= tau)
    return np.where(inside, np.pi / (2.0 * tau) * np.sin(np.pi * np.clip(t, 0.0, tau) / tau), 0.0)


# ------------------------------------------------------------------------------ force in space
def spatial_weights(z, at: float, *, spread: str = "five-slice") -> np.ndarray:
    """How the ball's force is shared among the slices (Eq. 13), centred at the point ``at``.

    Parameters
    ----------
    z : array_like, shape (n_slices,)
        Slice centres, m, equally spaced (``NormalModes.z``).
    at : float
        Impact point, m from the knob.
    spread : {"five-slice", "point"}, default "five-slice"
        ``"five-slice"``: the paper's weights (9 - k^2)/35 over slices i0 - 2 ... i0 + 2;
        ``"point"``: a single point force. Either is interpolated linearly between the two slices
        whose centres bracket ``at``, so the weights move smoothly with ``at``.

    Returns
    -------
    ndarray, shape (n_slices,)
        Non-negative weights summing to 1.

    Raises
    ------
    ValueError
        If ``at`` is off the bat (outside 0 <= at <= L, the ends of the slices); the message gives
        the range in m.

    Notes
    -----
    Eq. (13): w_{i0+k} = (9 - k^2)/35 for k = -2..2 (5, 8, 9, 8, 5 over 35). With
    ``alpha = (at - z_i0)/dz`` the interpolated weights are ``(1 - alpha) w(i0) + alpha w(i0 + 1)``;
    at a slice centre they are the paper's.

    Within 2.5 slices of an end (the last 2.9 cm of a 75-slice bat) the five slices would reach
    beyond the bat, where the ball touches nothing: the weights of the missing slices are dropped
    and the rest scaled up to sum to 1, so the whole impulse still lands on the bat and its centroid
    moves inward (by 1.2 slices for a ball centred on the very end). A point force beyond the last slice centre falls on
    the end slice. So every point of the bat can be hit, the same range as the rigid bat's, and the
    weights move continuously with ``at``.

    References
    ----------
    L. L. Van Zandt, Am. J. Phys. 60, 172 (1992), Eq. (13).

    Examples
    --------
    >>> import numpy as np
    >>> from batlab.impact import spatial_weights
    >>> z = (np.arange(10) + 0.5) * 0.1
    >>> print((35 * spatial_weights(z, 0.45)).round(2))
    [0. 0. 5. 8. 9. 8. 5. 0. 0. 0.]
    >>> print((35 * spatial_weights(z, 0.50)).round(2))
    [0.  0.  2.5 6.5 8.5 8.5 6.5 2.5 0.  0. ]
    >>> print((22 * spatial_weights(z, 0.95)).round(2))  # the end slice's centre: 5, 8, 9 kept
    [0. 0. 0. 0. 0. 0. 0. 5. 8. 9.]
    """
    z = _uniform_centres(z)
    check.choice("spread", spread, SPREADS)
    at = check.finite_float("at", at, "m")
    return _weight_matrix(z, np.array([at], dtype=float), spread)[0]


def _uniform_centres(z) -> np.ndarray:
    """``z`` as equally spaced slice centres, or raise."""
    z = check.finite_array("z", z, "m")
    if z.size < 2 or np.any(np.diff(z) <= 0):
        raise ValueError("`z` must hold at least two increasing slice centres (in m)")
    spacing = np.diff(z)
    if np.ptp(spacing) > 1e-9 * spacing[0]:
        raise ValueError("`z` must be equally spaced slice centres (in m)")
    return z


def _weight_matrix(z: np.ndarray, at: np.ndarray, spread: str) -> np.ndarray:
    """Weights of each point in ``at`` (shape (n,)): shape (n, n_slices), no loop over points.

    The stencil is laid on an index range padded beyond both ends, interpolated between the two
    slices that bracket the point, and cut to the slices that exist; a cut row is renormalised
    (the ball touches only the bat: the whole impulse lands on the slices it reaches, and the
    force's centroid moves inward). Rows that need no cut are the paper's, untouched.
    """
    stencil = _FIVE_SLICE if spread == "five-slice" else np.ones(1)
    half = stencil.size // 2
    n = z.size
    _check_impact_points(z, at, half, spread)
    dz = z[1] - z[0]
    position = (at - z[0]) / dz  # in units of slices from the first centre, -1/2 ... n - 1/2
    lower = np.clip(np.floor(position).astype(int), -1, n - 1)  # the slice centre below ``at``
    alpha = np.clip(position - lower, 0.0, 1.0)
    pad = half + 1  # padded index = slice index + pad
    # the point's share alpha of the stencil centred on slice lower + 1 and 1 - alpha of the one on
    # slice lower: column lower + j gets alpha s_(j-1) + (1 - alpha) s_j, j = -half ... half + 1
    # (s_k the stencil, zero beyond it), one assignment for every point
    shares = np.concatenate([[0.0], stencil, [0.0]])  # s_(j-1) for j = -half ... half + 2
    columns = (lower + pad)[:, None] + np.arange(-half, half + 2)[None, :]
    padded = np.zeros((at.size, n + 2 * pad))
    padded[np.arange(at.size)[:, None], columns] = (alpha[:, None] * shares[None, :-1]
                                                    + (1.0 - alpha)[:, None] * shares[None, 1:])
    weights = padded[:, pad:pad + n]
    on_bat = weights.sum(axis=1)
    cut = (padded[:, :pad] > 0.0).any(axis=1) | (padded[:, pad + n:] > 0.0).any(axis=1)
    weights[cut] /= on_bat[cut, None]
    return weights


def _check_impact_points(z: np.ndarray, at: np.ndarray, half: int, spread: str) -> None:
    if z.size < 2 * half + 2:
        raise ValueError(f"spread={spread!r} needs at least {2 * half + 2} slices; got {z.size}")
    dz = z[1] - z[0]
    low, high = z[0] - dz / 2, z[-1] + dz / 2  # the ends of the sliced bat, 0 and L
    slack = 1e-12 * (high - low)  # the centres' own rounding: n additions of dz
    bad = ~np.isfinite(at) | (at < low - slack) | (at > high + slack)
    if bad.any():
        value = at[np.flatnonzero(bad)[0]]
        low = 0.0 if abs(low) <= slack else low  # the knob, up to rounding
        raise ValueError(f"impact point `at` must lie on the bat, {low:.4g} <= at <= "
                         f"{high:.4g} (in m); got {value:.6g} m")


# ------------------------------------------------------------------------------ phi functions
def _phi(order: int, x: np.ndarray) -> np.ndarray:
    """phi_k(x) = sum_n x^n/(n + k)! for complex x with Re x <= 0, accurate for any abs(x).

    Taylor series inside abs(x) < 2; outside, the recurrence phi_{j+1} = (phi_j - 1/j!)/x from
    phi_0 = exp(x), which amplifies errors by at most 1/abs(x) < 1 per step.
    """
    return _phis(order, order, x)[0]


def _phis(low: int, high: int, x: np.ndarray) -> list[np.ndarray]:
    """[phi_low(x), ..., phi_high(x)] (see :func:`_phi`), each the same to the last bit as
    ``_phi(k, x)``: the orders share the test of abs(x), the powers of the series, the exponential
    and the recurrence, which passes through every lower order on its way to ``high``."""
    x = np.asarray(x, dtype=complex)
    results = [np.empty_like(x) for _ in range(low, high + 1)]
    small = np.abs(x) < _SERIES_RADIUS
    if small.any():
        xs = x[small]
        powers = np.empty((xs.size, _SERIES_TERMS + 1), dtype=complex)  # x^0 ... x^T, T = terms
        powers[:, 0], powers[:, 1:] = 1.0, xs[:, None]
        np.cumprod(powers, axis=1, out=powers)
        # coefficients[k, n] = 1/(n + k-th order)!: every order's series in one product
        coefficients = _INVERSE_FACTORIALS[np.arange(low, high + 1)[:, None]
                                           + np.arange(_SERIES_TERMS + 1)[None, :]]
        series = powers @ coefficients.T
        for k, result in enumerate(results):
            result[small] = series[:, k]
    if not small.all():
        large = ~small
        xl = x[large]
        value = np.exp(xl)  # phi_0
        for j in range(high):
            if j >= low:
                results[j - low][large] = value  # phi_j
            value = (value - _INVERSE_FACTORIALS[j]) / xl
        results[-1][large] = value
    return results


def _exponential_blend(a: np.ndarray, b: np.ndarray, t: np.ndarray) -> np.ndarray:
    """int_0^t exp(a s) exp(b (t - s)) ds = t exp(b t) phi_1((a - b) t), stable as a -> b."""
    x = (a - b) * t
    small = np.abs(x) < _SERIES_RADIUS
    safe = np.where(small, 1.0, a - b)
    direct = (np.exp(a * t) - np.exp(b * t)) / safe
    near = t * np.exp(b * t) * _phi(1, np.where(small, x, 0.0))
    return np.where(small, near, direct)


# ----------------------------------------------------------------- pulse convolutions (contact)
def _parabolic_convolution(lam: np.ndarray, t: np.ndarray, tau: float) -> np.ndarray:
    """I(t) = int_0^t g(s) e^{lam (t-s)} ds for Eq. (12)'s g, 0 <= t <= tau; shape (n_t, n_modes)."""
    u = (t / tau)[:, None]
    x = lam[None, :] * t[:, None]
    phi_2, phi_3 = _phis(2, 3, x)
    return 6.0 * u**2 * phi_2 - 12.0 * u**3 * phi_3


def _parabolic_rigid(t: np.ndarray, tau: float) -> tuple[np.ndarray, np.ndarray]:
    """(G, D): impulse so far int_0^t g and its integral int_0^t (t - s) g(s) ds, 0 <= t <= tau."""
    u = t / tau
    return 3.0 * u**2 - 2.0 * u**3, tau * (u**3 - 0.5 * u**4)


def _half_sine_convolution(lam: np.ndarray, t: np.ndarray, tau: float) -> np.ndarray:
    """I(t) for the half-sine pulse (kappa/2) sin(kappa s), kappa = pi/tau, 0 <= t <= tau."""
    kappa = np.pi / tau
    times, rates = t[:, None], lam[None, :]
    rising = _exponential_blend(1j * kappa, rates, times)
    falling = _exponential_blend(-1j * kappa, rates, times)
    return kappa / 2.0 * (rising - falling) / 2j


def _half_sine_rigid(t: np.ndarray, tau: float) -> tuple[np.ndarray, np.ndarray]:
    kappa = np.pi / tau
    return 0.5 * (1.0 - np.cos(kappa * t)), 0.5 * t - np.sin(kappa * t) / (2.0 * kappa)


_CLOSED_FORMS = {"parabolic": (_parabolic_convolution, _parabolic_rigid, parabolic_pulse),
                 "half-sine": (_half_sine_convolution, _half_sine_rigid, half_sine_pulse)}


def _quadrature_panels(lam: np.ndarray, tau: float) -> tuple[np.ndarray, np.ndarray, float]:
    """Composite 8-point Gauss-Legendre on [0, tau], panels short enough for the fastest kernel:
    panel edges (P + 1,), nodes (P, 8) in s, and the panel width h (|lambda| h <= 2)."""
    phase = float(np.max(np.abs(lam), initial=0.0)) * tau
    panels = int(math.ceil(phase / 2.0)) + 16
    edges = np.linspace(0.0, tau, panels + 1)
    width = tau / panels
    return edges, edges[:-1, None] + 0.5 * width * (_GAUSS_NODES[None, :] + 1.0), width


def _pulse_table(pulse: Pulse, lam: np.ndarray, tau: float):
    """The pulse sampled once, on the Gauss nodes of fixed panels over [0, tau] (see
    :func:`_convolution_table`): (edges, nodes, width, values)."""
    edges, nodes, width = _quadrature_panels(lam, tau)
    return edges, nodes, width, np.asarray(pulse(nodes, tau), dtype=float)


def _convolution_table(table, lam: np.ndarray, t: np.ndarray) -> np.ndarray:
    """I(t) = int_0^t g(s) exp(lam (t - s)) ds for 0 <= t <= tau, shape (n_t, n_modes), from samples
    of g on the Gauss nodes of fixed panels over [0, tau] (``table``: edges, nodes, width, values).

    The pulse is never evaluated again, whatever the times: whole panels accumulate,
    I(e_{p+1}) = exp(lam h) I(e_p) + J_p with J_p = int over panel p of g(s) exp(lam (e_{p+1} - s)),
    and the part [e_k, t] of the panel holding t is integrated by 8-point Gauss-Legendre with g
    replaced by its degree-7 interpolant on that panel (through its 8 samples; exact for a
    polynomial pulse such as Eq. (12)'s, and for a smooth one accurate like the quadrature itself).
    """
    edges, nodes, width, values = table
    weights = 0.5 * width * _GAUSS_WEIGHTS
    panel_ends = np.exp(lam[None, None, :] * (edges[1:, None, None] - nodes[:, :, None]))
    closing = np.einsum("pi,pim->pm", values * weights, panel_ends)  # J_p, (P, n_modes)
    cumulative = np.zeros((edges.size, lam.size), dtype=complex)  # I at the panel edges
    growth = np.exp(lam * width)
    for p in range(edges.size - 1):
        cumulative[p + 1] = growth * cumulative[p] + closing[p]
    coefficients = values @ _LEGENDRE_FROM_NODES.T  # Legendre series of g on each panel, (P, 8)
    panel = np.clip(np.floor(t / width).astype(int), 0, edges.size - 2)
    start = edges[panel]
    length = t - start
    result = np.empty((t.size, lam.size), dtype=complex)
    chunk = max(1, 2_000_000 // max(1, lam.size * _GAUSS_NODES.size))
    for first in range(0, t.size, chunk):
        rows = slice(first, first + chunk)
        fraction = 0.5 * (_GAUSS_NODES[None, :] + 1.0) * length[rows, None]  # s - e_k, (n, 8)
        local = 2.0 * fraction / width - 1.0  # s in the panel's own [-1, 1]
        interpolated = np.einsum("nim,nm->ni", np.polynomial.legendre.legvander(local, 7),
                                 coefficients[panel[rows]])
        kernel = np.exp(lam[None, None, :] * (length[rows, None, None] - fraction[:, :, None]))
        partial = np.einsum("ni,nim->nm", interpolated * (0.5 * length[rows, None] * _GAUSS_WEIGHTS),
                            kernel)
        result[rows] = np.exp(lam[None, :] * length[rows, None]) * cumulative[panel[rows]] + partial
    return result


def _quadrature_convolution(pulse: Pulse, lam: np.ndarray, t: np.ndarray,
                            tau: float) -> np.ndarray:
    """I(t) by quadrature for any pulse callable, 0 <= t <= tau (one sampling of the pulse)."""
    return _convolution_table(_pulse_table(pulse, lam, tau), lam, t)


def _quadrature_rigid(pulse: Pulse, t: np.ndarray, tau: float) -> tuple[np.ndarray, np.ndarray]:
    """(G, D) for a pulse callable: G(t) = int_0^t g and D(t) = int_0^t (t - s) g(s) ds = t G - int s g."""
    zero = np.zeros(1)
    edges, nodes, width, values = _pulse_table(pulse, zero, tau)
    impulse = _convolution_table((edges, nodes, width, values), zero, t)[:, 0].real
    moment = _convolution_table((edges, nodes, width, values * nodes), zero, t)[:, 0].real
    return impulse, t * impulse - moment


def _convolution(pulse, lam, t, tau):
    if callable(pulse):
        return _quadrature_convolution(pulse, lam, t, tau)
    return _CLOSED_FORMS[pulse][0](lam, t, tau)


def _rigid(pulse, t, tau):
    if callable(pulse):
        return _quadrature_rigid(pulse, t, tau)
    return _CLOSED_FORMS[pulse][1](t, tau)


def _check_pulse(pulse, tau: float):
    """Return the pulse name or callable; a callable must give finite values with unit integral."""
    if callable(pulse):
        impulse, _ = _quadrature_rigid(pulse, np.array([tau]), tau)
        if not np.isfinite(impulse[0]) or abs(impulse[0] - 1.0) > _PULSE_TOLERANCE:
            raise ValueError("a `pulse` callable f(t, contact_time) must integrate to 1 over "
                             f"0 <= t <= contact_time (per unit impulse, in 1/s); got "
                             f"{impulse[0]:.6g}")
        return pulse
    if isinstance(pulse, str) and pulse in PULSES:
        return pulse
    raise ValueError(f"`pulse` must be one of {', '.join(map(repr, PULSES))} or a callable "
                     f"f(t, contact_time) with unit integral; got {pulse!r}")


# ------------------------------------------------------------------------------------- damping
def _check_damping(q_factor, damping: str, decay_rate: str) -> float:
    check.choice("damping", damping, DAMPING)
    check.choice("decay_rate", decay_rate, DECAY_RATES)
    q = check.positive_float("q_factor", q_factor, allow_inf=True)  # Q in Sec. IV
    smallest = 0.5 if decay_rate == "omega/2Q" else 1.0
    if damping == "modal" and q <= smallest:
        raise ValueError(f"`q_factor` must exceed {smallest} for damping='modal' with "
                         f"decay_rate={decay_rate!r} (underdamped modes, r < omega); got {q:.6g}")
    return q


def _decay_rates(omega: np.ndarray, q: float, decay_rate: str) -> np.ndarray:
    """r_q = omega_q/(2Q) or omega_q/Q, 1/s; zero for Q = inf."""
    if math.isinf(q):
        return np.zeros_like(omega)
    return omega / (2.0 * q) if decay_rate == "omega/2Q" else omega / q


def _kernels(omega: np.ndarray, rates: np.ndarray, damping: str):
    """(lambda, omega_d, envelope rate) per elastic mode.

    The kernel is h(u) = exp(-envelope u) Im[exp(lambda u)]/omega_d.
    """
    if damping == "modal":
        damped = np.sqrt(omega**2 - rates**2)
        return -rates + 1j * damped, damped, np.zeros_like(omega)
    return 1j * omega, omega, rates


# ------------------------------------------------------------------------------------ response
@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class ImpactResponse:
    """The bat's motion after a hit: modal amplitudes and the fields they make (Eqs. 14-20).

    Build it with :func:`impact`. Every method takes a time ``t`` in s (a float or an array of any
    shape, before, during or after contact) and returns an array of shape ``t.shape + (k,)``.

    Attributes
    ----------
    modes : NormalModes
        The modes the response is built from (only the first ``n_modes`` are used).
    impact_point, contact_time, impulse, q_factor : float
        Impact point (m from the knob), contact time tau (s), impulse p0 on the bat along +y
        (N s), Q. (``at`` and ``duration`` are their deprecated old names.)
    damping, decay_rate, spread : str
        As given to :func:`impact`.
    pulse : str or callable
        As given to :func:`impact`.
    n_modes : int
        Modes kept, counting the rigid ones.
    weights : ndarray, shape (n_slices,)
        Share of the force on each slice (Eq. 13).
    modal_forces : ndarray, shape (n_modes,)
        f_q / g(t) = p0 sum_i W_q,i w_i, N s/sqrt(kg): the modal impulse (Eq. 18).
    decay_rates : ndarray, shape (n_modes,)
        r_q, 1/s.
    """

    modes: NormalModes
    impact_point: float
    contact_time: float
    impulse: float
    q_factor: float
    damping: str
    decay_rate: str
    pulse: str | Pulse
    spread: str
    n_modes: int
    weights: np.ndarray = check.frozen_field()
    modal_forces: np.ndarray = check.frozen_field()
    decay_rates: np.ndarray = check.frozen_field()
    _rates: np.ndarray = check.frozen_field(repr=False)  # lambda per elastic mode
    _damped: np.ndarray = check.frozen_field(repr=False)  # omega_d (modal) or omega (envelope)
    _envelope: np.ndarray = check.frozen_field(repr=False)  # envelope decay rate, 1/s
    _at_end: np.ndarray = check.frozen_field(repr=False)  # I(tau) per elastic mode
    _first_moment: float = dataclasses.field(repr=False)  # int_0^tau s g(s) ds, s

    at = renamed_attribute("impact_point", "at")
    duration = renamed_attribute("contact_time", "duration")

    # ------------------------------------------------------------------ basic properties
    @property
    def n_rigid(self) -> int:
        """Rigid modes among those kept (2 for a free bat)."""
        return min(self.modes.n_rigid, self.n_modes)

    @property
    def angular_frequencies(self) -> np.ndarray:
        """omega_q of the kept modes, rad/s."""
        return self.modes.angular_frequencies[:self.n_modes]

    @property
    def z(self) -> np.ndarray:
        """Slice centres, m."""
        return self.modes.z

    @property
    def face_z(self) -> np.ndarray:
        """Positions of the faces between slices, m, shape (n_slices - 1,)."""
        return self.modes.sliced.face_z

    def _times(self, t) -> np.ndarray:
        """``t`` as finite times (s), refused before any work when its temporaries would not fit."""
        _check_size("t", np.size(t) if not isinstance(t, (str, bytes)) else 1, self.n_modes,
                    self.modes.n_slices)
        return _times(t)

    # ------------------------------------------------------------------ modal amplitudes
    def contact_force(self, t) -> np.ndarray:
        """The ball's total force on the bat along +y, N, the shape of ``t`` (Eq. 12)."""
        t = self._times(t)
        function = self.pulse if callable(self.pulse) else _CLOSED_FORMS[self.pulse][2]
        inside = (t >= 0.0) & (t <= self.contact_time)
        clipped = np.clip(t, 0.0, self.contact_time)
        return np.where(inside, self.impulse * np.asarray(function(clipped, self.contact_time)), 0.0)

    def amplitudes(self, t) -> np.ndarray:
        """Modal amplitudes A_q(t), m sqrt(kg), shape ``t.shape + (n_modes,)`` (Eqs. 19-20)."""
        t = self._times(t)
        return self._modal(t.ravel())[0].reshape(t.shape + (self.n_modes,))

    def amplitude_rates(self, t) -> np.ndarray:
        """dA_q/dt, m sqrt(kg)/s, shape ``t.shape + (n_modes,)``."""
        t = self._times(t)
        return self._modal(t.ravel())[1].reshape(t.shape + (self.n_modes,))

    def _modal(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(A, A') per unit modal impulse times f_q, each shape (n_t, n_modes), for a flat ``t``."""
        tau = self.contact_time  # tau in Eq. (12)
        during = (t > 0.0) & (t < tau)
        after = t >= tau
        elastic = self._rates.size
        integral = np.zeros((t.size, elastic), dtype=complex)
        if during.any() and elastic:
            integral[during] = _convolution(self.pulse, self._rates, t[during], tau)
        integral[after] = np.exp(self._rates[None, :] * (t[after, None] - tau)) * self._at_end
        envelope = np.exp(-self._envelope[None, :] * np.clip(t, 0.0, None)[:, None])
        shape = envelope * integral.imag / self._damped
        rate = envelope * ((self._rates * integral).imag - self._envelope * integral.imag) \
            / self._damped
        impulse_so_far, rigid_shape = self._rigid_history(t, during, after)
        unit = np.concatenate([np.repeat(rigid_shape[:, None], self.n_rigid, axis=1), shape], axis=1)
        unit_rate = np.concatenate([np.repeat(impulse_so_far[:, None], self.n_rigid, axis=1), rate],
                                   axis=1)
        return unit * self.modal_forces, unit_rate * self.modal_forces

    def _rigid_history(self, t, during, after) -> tuple[np.ndarray, np.ndarray]:
        """Impulse so far G(t) and D(t) = int_0^t G, for the rigid (omega = 0) modes."""
        impulse_so_far = np.zeros(t.size)
        displacement = np.zeros(t.size)
        if during.any():
            impulse_so_far[during], displacement[during] = _rigid(self.pulse, t[during],
                                                                  self.contact_time)
        impulse_so_far[after] = 1.0
        displacement[after] = t[after] - self._first_moment
        return impulse_so_far, displacement

    # ------------------------------------------------------------------ fields on the slices
    def _field(self, t, which: str, rows: str, elastic: bool) -> np.ndarray:
        t = self._times(t)
        amplitudes, rates = self._modal(t.ravel())
        field = self._combine(amplitudes if which == "amplitude" else rates, rows, elastic)
        return field.reshape(t.shape + (field.shape[1],))

    def _combine(self, values: np.ndarray, rows: str, elastic: bool) -> np.ndarray:
        """sum_q values_q Psi_q over the kept (elastic: non-rigid) modes, shape (n_t, n_slices)."""
        shapes = getattr(self.modes, rows)[:self.n_modes]
        first = self.n_rigid if elastic else 0
        return values[:, first:] @ shapes[first:]

    def displacement(self, t) -> np.ndarray:
        """Lab-frame y_i(t) at the slice centres, m, rigid motion included (Eq. 14)."""
        return self._field(t, "amplitude", "displacement", elastic=False)

    def velocity(self, t) -> np.ndarray:
        """Lab-frame dy_i/dt at the slice centres, m/s."""
        return self._field(t, "rate", "displacement", elastic=False)

    def rotation(self, t) -> np.ndarray:
        """Lab-frame slice rotations phi_i(t), rad (a rigid turn has phi = -dy/dz)."""
        return self._field(t, "amplitude", "rotation", elastic=False)

    def rotation_rate(self, t) -> np.ndarray:
        """Lab-frame dphi_i/dt, rad/s."""
        return self._field(t, "rate", "rotation", elastic=False)

    def elastic_displacement(self, t) -> np.ndarray:
        """y_i(t) without the rigid modes: the bat's rest frame of Figs. 4-5, m."""
        return self._field(t, "amplitude", "displacement", elastic=True)

    def elastic_velocity(self, t) -> np.ndarray:
        """dy_i/dt without the rigid modes, m/s."""
        return self._field(t, "rate", "displacement", elastic=True)

    def elastic_rotation(self, t) -> np.ndarray:
        """phi_i(t) without the rigid modes, rad."""
        return self._field(t, "amplitude", "rotation", elastic=True)

    def elastic_rotation_rate(self, t) -> np.ndarray:
        """dphi_i/dt without the rigid modes, rad/s."""
        return self._field(t, "rate", "rotation", elastic=True)

    def displacement_at(self, t, z, *, elastic: bool = False) -> np.ndarray:
        """Displacement at arbitrary points ``z`` (m) on the axis, m, shape ``t.shape + z.shape``.

        Linear between slice centres; beyond the first or last centre (toward the knob or the barrel
        end) the end slice moves as a rigid body, y_0 - phi_0 (z - z_0).
        """
        z = check.numbers("z", z, "m", what="points")
        points = _axis_points(self.z, z.ravel(), self.modes.bat.length)
        t = self._times(t)
        amplitudes = self._modal(t.ravel())[0]
        y = self._combine(amplitudes, "displacement", elastic)
        phi = self._combine(amplitudes, "rotation", elastic)
        return _interpolate_axis(self.z, points, y, phi).reshape(t.shape + z.shape)

    def surface_velocity(self, t) -> np.ndarray:
        """Force-weighted elastic velocity sum_i w_i dy_i/dt at the impact point, m/s, ``t.shape``."""
        return self.elastic_velocity(t) @ self.weights

    def surface_displacement(self, t) -> np.ndarray:
        """Force-weighted elastic displacement sum_i w_i y_i at the impact point, m, ``t.shape``."""
        return self.elastic_displacement(t) @ self.weights

    def bending_moment(self, t) -> np.ndarray:
        """M_j = Y I_j (phi_{j+1} - phi_j)/dz at the faces, N m, shape ``t.shape + (n_slices - 1,)``.

        Positive when the bat bends concave toward the catcher (-y), stretching the pitcher's side.
        """
        sliced = self.modes.sliced
        stiffness = sliced.bat.youngs_modulus * sliced.face_area_moment  # Y I_j, Eq. (6)
        return stiffness * self._curvature(t)

    def surface_strain(self, t) -> np.ndarray:
        """Strain of the pitcher-side (+y) surface fibre, R_j (phi_{j+1} - phi_j)/dz, at the faces.

        Dimensionless, shape ``t.shape + (n_slices - 1,)``; positive = tension on the pitcher's side,
        the catcher's side then carries the opposite strain.
        """
        radius = self.modes.bat.radius(self.face_z)  # R_j at the faces
        return radius * self._curvature(t)

    def _curvature(self, t) -> np.ndarray:
        phi = self._field(t, "amplitude", "rotation", elastic=True)
        return np.diff(phi, axis=-1) / self.modes.sliced.slice_length


def _check_size(name: str, n_times: int, n_modes: int, n_slices: int) -> None:
    """Refuse a time grid whose temporaries would not fit: about 12 complex numbers per time and mode
    (the convolutions, kernels and amplitudes) and 4 doubles per time and slice (the fields)."""
    estimate = n_times * (12 * 16 * n_modes + 4 * 8 * n_slices)
    check.memory(name, f"{n_times} times", estimate,
                 f"{n_times} times x {n_modes} modes x {n_slices} slices; use fewer times (or modes)")


def _times(t) -> np.ndarray:
    t = check.numbers("t", t, "s", what="times")
    bad = ~np.isfinite(t)
    if bad.any():
        value = t.flat[np.flatnonzero(bad)[0]]
        raise ValueError(f"times `t` must be finite numbers (in s); got {value}")
    return t


def _axis_points(z: np.ndarray, points: np.ndarray, length: float) -> np.ndarray:
    bad = ~np.isfinite(points) | (points < 0.0) | (points > length)
    if bad.any():
        raise ValueError(f"points `z` must satisfy 0 <= z <= {length:.4g} (in m); "
                         f"got {points[np.flatnonzero(bad)[0]]:.6g} m")
    return points


def _interpolate_axis(z, points, y, phi) -> np.ndarray:
    """y at ``points`` from slice values, shapes (n_t, n_slices) -> (n_t, n_points)."""
    index = np.clip(np.searchsorted(z, points) - 1, 0, z.size - 2)
    share = np.clip((points - z[index]) / (z[index + 1] - z[index]), 0.0, 1.0)
    inside = y[:, index] * (1.0 - share) + y[:, index + 1] * share
    below, above = points < z[0], points > z[-1]
    inside[:, below] = y[:, :1] - phi[:, :1] * (points[below] - z[0])
    inside[:, above] = y[:, -1:] - phi[:, -1:] * (points[above] - z[-1])
    return inside


# ------------------------------------------------------------------------------------- impact
def _contact_time(contact_time) -> float:
    """The contact time tau, s: positive; a UnitWarning when it looks like milliseconds."""
    tau = check.positive_float("contact_time", contact_time, "s")
    check.contact_time("contact_time", tau)
    return tau


def _impulse(impulse) -> float:
    """p0, N s: finite and nonzero (with no impulse nothing moves: no breaking side, no arrival)."""
    p0 = check.finite_float("impulse", impulse, "N s")
    if p0 == 0.0:
        raise ValueError("`impulse` must be nonzero (in N s; a hit has impulse = m (v_i - v') < 0): "
                         "with none nothing moves, and there is no strain, breaking side or arrival "
                         "to find; got 0 N s. Use impulse=1 (the default) for per-unit results")
    return p0


def _impact_points(at) -> np.ndarray:
    return check.numbers("at", at, "m", what="impact point")


@renamed_keywords(duration="contact_time")
def impact(modes: NormalModes, at: float, *, contact_time: float = 1.5e-3, impulse: float = 1.0,
           q_factor: float = 10.0, damping: str = "modal", decay_rate: str = "omega/2Q",
           n_modes: int | None = None, pulse: str | Pulse = "parabolic",
           spread: str = "five-slice") -> ImpactResponse:
    """The bat's response to the ball's blow at ``at`` (Eqs. 12-20).

    Parameters
    ----------
    modes : NormalModes
        From :func:`batlab.normal_modes` (either scheme; free or held bat).
    at : float
        Impact point, m from the knob (see :func:`spatial_weights` for the allowed range).
    contact_time : float, default 1.5e-3
        Contact time tau, s (the paper: 1.5 ms; 0.6 ms in Sec. VIII). (``duration=`` is its
        deprecated old name.)
    impulse : float, default 1.0
        Impulse p0 the ball gives the bat along +y (toward the pitcher), N s, nonzero; a real hit has
        p0 = m (v_i - v') < 0. The default, +1 N s, gives the response per unit impulse (every
        output is proportional to p0); for a real hit pass
        ``impulse=bl.collision(bat, at, swing).impulse`` (about -11.3 N s for the paper's swing at
        0.70 m).
    q_factor : float, default 10.0
        Quality factor Q of every elastic mode (the paper: ~10); ``math.inf`` for no damping.
    damping : {"modal", "envelope"}, default "modal"
        Damped modal ODE, or the paper's undamped A_q(t) times exp(-r t).
    decay_rate : {"omega/2Q", "omega/Q"}, default "omega/2Q"
        r = omega/(2Q) (the usual Q) or omega/Q (the OCR reading of the paper).
    n_modes : int or None, default None
        How many of ``modes`` to keep (counting rigid ones); None keeps all.
    pulse : {"parabolic", "half-sine"} or callable, default "parabolic"
        Force history per unit impulse; a callable ``f(t, contact_time)`` (1/s, unit integral,
        zero outside [0, contact_time]) is integrated by quadrature.
    spread : {"five-slice", "point"}, default "five-slice"
        How the force is shared among slices (Eq. 13).

    Returns
    -------
    ImpactResponse

    Raises
    ------
    ValueError
        For an impact point off the bat or too near an end for the spread, a non-positive or NaN
        contact time, a zero impulse (nothing would move: no strain, breaking side or arrival), Q <= 0
        (or too small for underdamped modal damping), an unknown damping, decay-rate, pulse or
        spread name, or a pulse callable without unit integral.
    TypeError
        If ``modes`` is not a NormalModes (the message says how to get one from a Bat).

    Warns
    -----
    UnitWarning
        For a contact time above 20 ms: contact times are 0.5-2 ms, so it is most likely in ms.

    Notes
    -----
    Eq. (17): A_q'' = -omega_q^2 A_q + f_q(t), f_q(t) = p0 g(t) sum_i W_q,i w_i (Eq. 18, left vectors
    W for the paper scheme). Eq. (19): A_q = (1/omega_q) int sin omega_q (t - t') f_q(t') dt'. For
    t >= tau (Eq. 20), A_q = -(f~_q/omega^4) [sin omega t (omega tau cos omega tau + omega tau -
    2 sin omega tau) - cos omega t (omega tau sin omega tau - 2 + 2 cos omega tau)] with
    f~_q = 6 f_q/tau^3. See the module notes for the damped kernel and the rigid limit.

    References
    ----------
    L. L. Van Zandt, Am. J. Phys. 60, 172 (1992), Eqs. (12)-(20) and Sec. V.

    Examples
    --------
    Momentum after the hit is the impulse, whatever the truncation:

    >>> import batlab as bl
    >>> from batlab.impact import impact
    >>> rod = bl.Bat.uniform(length=0.864, radius=0.03, density=700.0,
    ...                      youngs_modulus=1.2e10, shear_modulus=8.8e8)
    >>> modes = bl.normal_modes(rod, 60, 12, scheme="consistent")
    >>> hit = impact(modes, 0.65, impulse=-2.0)
    >>> momentum = hit.velocity(3e-3) @ modes.sliced.slice_mass
    >>> print(f"{momentum:.6f} N s")
    -2.000000 N s
    """
    check.instance("modes", modes, NormalModes)
    tau = _contact_time(contact_time)  # tau in Eq. (12)
    p0 = _impulse(impulse)  # p0 in Eq. (12)
    q = _check_damping(q_factor, damping, decay_rate)
    check.choice("spread", spread, SPREADS)
    pulse = _check_pulse(pulse, tau)
    count = modes.n_modes if n_modes is None else check.whole_number("n_modes", n_modes, 1,
                                                                     modes.n_modes)
    at = check.finite_float("at", at, "m")
    weights = _weight_matrix(modes.z, np.array([at]), spread)[0]
    modal_forces = p0 * (modes.left_displacement[:count] @ weights)  # f_q/g(t), Eq. (18)
    omega = modes.angular_frequencies[:count]  # omega_q in Eq. (17)
    rates = _decay_rates(omega, q, decay_rate)
    rigid = min(modes.n_rigid, count)
    lam, damped, envelope = _kernels(omega[rigid:], rates[rigid:], damping)
    at_end = _convolution(pulse, lam, np.array([tau]), tau)[0] if lam.size else lam
    impulse_at_end, displacement_at_end = _rigid(pulse, np.array([tau]), tau)
    first_moment = float(tau * impulse_at_end[0] - displacement_at_end[0])  # int s g ds
    return ImpactResponse(
        modes=modes, impact_point=at, contact_time=tau, impulse=p0, q_factor=q, damping=damping,
        decay_rate=decay_rate, pulse=pulse, spread=spread, n_modes=count, weights=weights,
        modal_forces=modal_forces, decay_rates=rates, _rates=lam, _damped=damped,
        _envelope=envelope, _at_end=at_end,
        _first_moment=first_moment)


# -------------------------------------------------------------------------- elastic admittance
@renamed_keywords(duration="contact_time")
def elastic_admittance(modes: NormalModes, at, *, contact_time: float = 1.5e-3,
                       q_factor: float = 10.0, damping: str = "modal",
                       decay_rate: str = "omega/2Q", n_modes: int | None = None,
                       pulse: str | Pulse = "parabolic", spread: str = "five-slice",
                       per_mode: bool = False) -> float | np.ndarray:
    """The paper's ``a``: elastic surface velocity at the impact point at t = tau per unit impulse.

    Parameters
    ----------
    modes : NormalModes
    at : float or array_like
        Impact points, m from the knob (any shape; vectorised, no loop over points).
    contact_time, q_factor, damping, decay_rate, n_modes, pulse, spread
        As for :func:`impact` (``duration=`` is the deprecated old name of ``contact_time``).
    per_mode : bool, default False
        Return each elastic mode's contribution instead of their sum.

    Returns
    -------
    float or ndarray
        a in (m/s)/(N s): a float for one point, else read-only with the shape of ``at``
        (``at.shape + (n_elastic,)`` with ``per_mode``); positive when the surface gives way along
        the force on it (a "mushy" hit).

    Raises
    ------
    ValueError
        As for :func:`impact`.

    Notes
    -----
    a(at) = sum_{q elastic} (w(at).W_q) (w(at).Psi_q) gdot_q(tau), gdot_q the modal velocity per unit
    modal impulse; v_vib = a p0 enters the restitution condition (Eqs. 23-26). Equal to
    ``impact(...).surface_velocity(tau) / impulse``.

    References
    ----------
    L. L. Van Zandt, Am. J. Phys. 60, 172 (1992), Eqs. (23)-(26).

    Examples
    --------
    >>> import numpy as np, batlab as bl
    >>> from batlab.impact import elastic_admittance, impact
    >>> rod = bl.Bat.uniform(length=0.864, radius=0.03, density=700.0,
    ...                      youngs_modulus=1.2e10, shear_modulus=8.8e8)
    >>> modes = bl.normal_modes(rod, 60, 12, scheme="consistent")
    >>> a = elastic_admittance(modes, [0.5, 0.65])
    >>> hit = impact(modes, 0.65)
    >>> print(bool(np.isclose(a[1], hit.surface_velocity(1.5e-3))))
    True
    """
    check.instance("modes", modes, NormalModes)
    tau = _contact_time(contact_time)  # tau in Eq. (12)
    q = _check_damping(q_factor, damping, decay_rate)
    check.choice("spread", spread, SPREADS)
    pulse = _check_pulse(pulse, tau)
    count = modes.n_modes if n_modes is None else check.whole_number("n_modes", n_modes, 1,
                                                                     modes.n_modes)
    check.flag("per_mode", per_mode)
    points = _impact_points(at)
    check.memory("at", f"{points.size} points", 8 * points.size * (2 * modes.n_slices + 4 * count),
                 f"{points.size} impact points x {modes.n_slices} slices; use fewer points")
    weights = _weight_matrix(modes.z, points.ravel(), spread)
    rigid = min(modes.n_rigid, count)
    omega = modes.angular_frequencies[rigid:count]
    lam, damped, envelope = _kernels(omega, _decay_rates(omega, q, decay_rate), damping)
    at_end = _convolution(pulse, lam, np.array([tau]), tau)[0] if lam.size else lam
    modal_velocity = np.exp(-envelope * tau) * ((lam * at_end).imag - envelope * at_end.imag) / damped
    drive = weights @ np.ascontiguousarray(modes.left_displacement[rigid:count].T)  # w . W_q
    response = weights @ np.ascontiguousarray(modes.displacement[rigid:count].T)  # w . Psi_q
    contributions = drive * response * modal_velocity
    if per_mode:
        return check.readonly(contributions.reshape(points.shape + (count - rigid,)))
    return check.float_or_readonly(contributions.sum(axis=1).reshape(points.shape))


# ---------------------------------------------------------------------- the breaking question
@dataclasses.dataclass(frozen=True, kw_only=True)
class BreakingPoint:
    """Where and when the surface strain is largest, and which side is stretched.

    Attributes
    ----------
    position : float
        Face position, m from the knob.
    time : float
        s after first contact.
    strain : float
        The largest tensile surface strain (positive, dimensionless; per the response's impulse).
    side : str
        ``"pitcher"`` or ``"catcher"``: the side of the bat whose surface is in tension there (wood
        splinters where it is stretched).
    bending_moment : float
        M_j there, N m (positive bends the bat concave toward the catcher).
    """

    position: float
    time: float
    strain: float
    side: str
    bending_moment: float


def breaking_point(response: ImpactResponse, *, times=None,
                   region: tuple[float, float] | None = None) -> BreakingPoint:
    """Where along the bat, and when, the surface strain is largest, and on which side.

    Parameters
    ----------
    response : ImpactResponse
        Use a physical sign for the impulse (p0 < 0: the ball pushes the bat toward the catcher).
    times : array_like, optional
        Times searched, s; default 0-6 ms in steps of 10 microseconds.
    region : (float, float), optional
        Only faces with ``region[0] <= z <= region[1]`` (m), e.g. the handle; default the whole bat.

    Returns
    -------
    BreakingPoint

    Raises
    ------
    ValueError
        For bad times or region, or when the strain is exactly zero at every time searched (e.g. all
        before contact): then no side is stretched and there is no breaking point to report.

    Notes
    -----
    Surface strain of the pitcher-side fibre eps_j = R_j (phi_{j+1} - phi_j)/dz; the pitcher's side
    is in tension when eps_j > 0, the catcher's when eps_j < 0. The bat bending concave toward the
    pitcher stretches the catcher's side.

    References
    ----------
    L. L. Van Zandt, Am. J. Phys. 60, 172 (1992), Sec. V (bats break on the catcher's side).

    Examples
    --------
    >>> import batlab as bl
    >>> from batlab.impact import breaking_point, impact
    >>> rod = bl.Bat.uniform(length=0.864, radius=0.03, density=700.0,
    ...                      youngs_modulus=1.2e10, shear_modulus=8.8e8)
    >>> hit = impact(bl.normal_modes(rod, 60, 12, scheme="consistent"), 0.432, impulse=-1.0)
    >>> point = breaking_point(hit)
    >>> print(point.side, round(point.position, 2))
    catcher 0.43
    """
    check.instance("response", response, ImpactResponse)
    if times is None:
        times = np.linspace(*STING_WINDOW, 601)
    times = check.finite_array("times", np.atleast_1d(times), "s")
    faces = response.face_z
    low, high = (0.0, response.modes.bat.length) if region is None else _pair("region", region, "m")
    inside = (faces >= low) & (faces <= high)
    if not inside.any():
        raise ValueError(f"`region` must contain a face between slices (0 <= z <= "
                         f"{response.modes.bat.length:.4g} m); got {region}")
    strain = response.surface_strain(times)[:, inside]
    row, column = np.unravel_index(int(np.argmax(np.abs(strain))), strain.shape)
    value = float(strain[row, column])
    if value == 0.0:
        raise ValueError("the response has no surface strain at `times` in `region` (all exactly "
                         "zero), so no side is stretched: there is no breaking point; pass times "
                         "after contact starts (t > 0 s)")
    moment = float(response.bending_moment(times[row])[np.flatnonzero(inside)[column]])
    return BreakingPoint(position=float(faces[inside][column]), time=float(times[row]),
                         strain=abs(value), side="pitcher" if value > 0 else "catcher",
                         bending_moment=moment)


# ---------------------------------------------------------------------------- the handle claim
def arrival_time(response: ImpactResponse, position, *, threshold: float = 0.01,
                 window: tuple[float, float] = STING_WINDOW, n_times: int = 6001,
                 frame: str = "lab") -> float | np.ndarray:
    """When the disturbance reaches ``position``: first time abs(y) exceeds ``threshold`` of its peak.

    Parameters
    ----------
    response : ImpactResponse
    position : float or array_like
        Points on the axis, m from the knob (0 is the knob; the hands hold z ~ 0.1-0.2 m).
    threshold : float, default 0.01
        Fraction of the largest abs(y) over the window, 0 < threshold < 1.
    window : (float, float), default (0, 6e-3)
        Time window, s.
    n_times : int, default 6001
        Samples in the window (linear interpolation between them).
    frame : {"lab", "rest"}, default "lab"
        ``"lab"``: the full motion, rigid modes included (the physical answer); ``"rest"``: the
        elastic part alone, as in Figs. 4-5 (there the knob carries minus the rigid motion from
        t = 0, so the rest frame hides the arrival).

    Returns
    -------
    float or ndarray
        Arrival times in s: a float for one position, else the shape of ``position``.

    Raises
    ------
    ValueError
        For a position off the bat, a bad threshold, window or frame, a time grid too large for
        memory, or a position that does not move in the window (its arrival is undefined, not 0).

    Notes
    -----
    Modal truncation is not causal: a truncated sum moves the knob at once. The leak shrinks as
    modes are added; check convergence with the consistent scheme and many modes.

    Examples
    --------
    >>> import batlab as bl
    >>> from batlab.impact import arrival_time, impact
    >>> rod = bl.Bat.uniform(length=0.864, radius=0.03, density=700.0,
    ...                      youngs_modulus=1.2e10, shear_modulus=8.8e8)
    >>> modes = bl.normal_modes(rod, 60, 120, scheme="consistent")
    >>> hit = impact(modes, 0.65, q_factor=float("inf"))
    >>> print(f"{1e3 * arrival_time(hit, 0.0):.2f} ms")
    0.90 ms
    """
    points = _check_arrival(response, position, threshold, window, n_times, frame)
    start, stop = _pair("window", window, "s")
    count = int(n_times)
    times = np.linspace(start, stop, count)
    motion = np.abs(response.displacement_at(times, points.ravel(), elastic=frame == "rest"))
    level = threshold * motion.max(axis=0)
    _check_moves(motion, points)
    first = np.argmax(motion > level, axis=0)
    before = np.maximum(first - 1, 0)
    columns = np.arange(points.size)
    y0, y1 = motion[before, columns], motion[first, columns]
    share = np.where(y1 > y0, (level - y0) / np.where(y1 > y0, y1 - y0, 1.0), 0.0)
    return check.float_or_readonly((times[before] + np.clip(share, 0.0, 1.0)
                                    * (times[first] - times[before])).reshape(points.shape))


def _pair(name: str, pair, unit: str) -> tuple[float, float]:
    """A (start, stop) pair of finite numbers with start < stop, or raise naming ``name``."""
    try:
        low, high = pair
    except (TypeError, ValueError):
        raise TypeError(f"`{name}` must be a pair (start, stop) in {unit}; got {pair!r}") from None
    low, high = check.finite_float(name, low, unit), check.finite_float(name, high, unit)
    if not high > low:
        raise ValueError(f"`{name}` must satisfy start < stop (in {unit}); got ({low:.6g}, {high:.6g})")
    return low, high


def _check_arrival(response, position, threshold, window, n_times, frame) -> np.ndarray:
    """The checked arguments of :func:`arrival_time`; returns the positions as an array."""
    check.instance("response", response, ImpactResponse)
    check.choice("frame", frame, ("lab", "rest"))
    check.in_range("threshold", threshold, 0.0, 1.0, low_open=True, high_open=True)
    _pair("window", window, "s")
    count = check.whole_number("n_times", n_times, 3)
    points = check.numbers("position", position, "m")
    length = response.modes.bat.length
    bad = ~np.isfinite(points) | (points < 0.0) | (points > length)
    if bad.any():
        raise ValueError(f"`position` must satisfy 0 <= position <= {length:.4g} (in m, on the bat); "
                         f"got {points[bad].flat[0]:.6g} m")
    _check_size("n_times", count, response.n_modes, response.modes.n_slices + points.size)
    return points


def _check_moves(motion: np.ndarray, points: np.ndarray) -> None:
    """Every position must move in the window, else its arrival time is undefined (not t = 0)."""
    still = motion.max(axis=0) == 0.0
    if still.any():
        where = points.ravel()[np.flatnonzero(still)[0]]
        raise ValueError(f"`position` {where:.4g} m does not move at all in the `window`, so the "
                         "disturbance never arrives there: widen the window past the contact")

