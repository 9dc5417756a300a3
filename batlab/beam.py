"""The sliced loaf: a bat cut into N slices, and its mass and stiffness matrices (Eqs. 1-9).

Slice i (0-based here, 1-based in the paper) has a transverse displacement y_i (m) and a rotation
phi_i (rad) about a transverse axis; the paper's Phi_i = phi_i dz. The unknowns are stored
interleaved, ``x = [y_0, phi_0, y_1, phi_1, ...]``, so that every matrix is banded (half-bandwidth 3).

Everything is assembled from the forces and torques on the faces between neighbouring slices:

* shear force on the upper face of slice j (Eq. 1-3): ``F_j = kappa S A_j gamma_j`` with the shear
  strain ``gamma_j = (y_{j+1} - y_j)/dz + phi_j`` (scheme ``"paper"``) or
  ``gamma_j = (y_{j+1} - y_j)/dz + (phi_j + phi_{j+1})/2`` (scheme ``"consistent"``); it pushes slice
  j by +F_j and slice j+1 by -F_j;
* bending torque through face j (Eqs. 4-7): ``M_j = Y (A R^2/4)_j (phi_{j+1} - phi_j)/dz``, +M_j on
  slice j and -M_j on slice j+1;
* shear torque (Eq. 8): each face's shear force acts on both its slices with arm dz/2, in the same
  sense, ``-(dz/2) F_j`` on slice j and on slice j+1.

Free ends: the end slices feel only their one inner neighbour. With the equations written as
``M x'' = -K x``, the ``"consistent"`` K is the Hessian of the strain energy (symmetric); the
``"paper"`` K is not symmetric, because its shear strain uses the lower slice's rotation while its
shear torque uses both faces. ``"printed-9a"`` is the paper's Eq. (9a) exactly as printed, which drops
the ``(Delta A / A) Phi_{i-1}`` term that Eq. (3) has: with it rigid rotation is no longer a zero mode
(kept for demonstration only).

=============  =========================  ========  ========
symbol         name                       unit      paper
=============  =========================  ========  ========
N              ``n_slices``               -         Sec. III
dz             ``slice_length``           m         Eq. (1a)
z_i            ``z`` (slice centres)      m         Fig. 1
m_i            ``slice_mass``             kg        Eq. (3)
m_i R_i^2/4    ``slice_rotary_inertia``   kg m^2    Eq. (9b)
A_j            ``face_area``              m^2       Eq. (1a)
A_j R_j^2/4    ``face_area_moment``       m^4       Eq. (6)
=============  =========================  ========  ========

Where the radius is sampled (the paper does not say) moves mode 3 by several per cent at N = 75.
``sampling="centre"`` (default): slice mass and rotary inertia integrated over each slice, face area
and area moment at the faces z = j dz. ``sampling="upper-face"``: the paper's literal reading, the
upper face's A_i (and R_i) also used for slice i's mass m_i = rho A_i dz and inertia m_i R_i^2/4.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import scipy.sparse as sparse

from . import _validate as check
from .geometry import Bat

__all__ = ["SCHEMES", "SAMPLINGS", "MAX_SLICES", "Clamp", "Grip", "SlicedBat", "slice_bat",
           "grip_damping_matrix", "shear_cutoff_hz"]

SCHEMES = ("paper", "consistent", "printed-9a")
SAMPLINGS = ("centre", "upper-face")

_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(7)  # as in batlab.geometry


@dataclasses.dataclass(frozen=True, kw_only=True)
class Grip:
    """Hands holding the handle, as springs spread over the grip ``start <= z <= end``.

    Parameters
    ----------
    start, end : float
        Ends of the grip, m from the knob (0 <= start < end <= L).
    stiffness : float
        Transverse stiffness per unit length of grip, N/m^2 (force per displacement per metre).
    rotational_stiffness : float, default 0.0
        Rotational stiffness per unit length, N m/(rad m) = N.
    damping : float, default 0.0
        Transverse viscous damping per unit length of grip, N s/m^2 (force per velocity per metre),
        >= 0. It does not enter the stiffness or the normal modes; :func:`grip_damping_matrix`
        builds the damping matrix C of ``M x'' + C x' + K x = f`` for a time integration (see
        :mod:`batlab.coupled`).
    """

    start: float = 0.0
    end: float = 0.15
    stiffness: float
    rotational_stiffness: float = 0.0
    damping: float = 0.0

    def __post_init__(self) -> None:
        _check_span(self, "Grip")
        object.__setattr__(self, "stiffness", check.positive_float("stiffness", self.stiffness,
                                                                   "N/m^2"))
        for field, unit in (("rotational_stiffness", "N"), ("damping", "N s/m^2")):
            value = check.finite_float(field, getattr(self, field), unit)
            if value < 0.0:
                raise ValueError(f"`{field}` must be >= 0 {unit}; got {value:.6g} {unit}")
            object.__setattr__(self, field, value)


@dataclasses.dataclass(frozen=True, kw_only=True)
class Clamp:
    """A handle clamped rigidly over ``start <= z <= end``: the slices whose centres lie there are fixed.

    Parameters
    ----------
    start, end : float
        Ends of the clamp, m from the knob (0 <= start < end <= L).
    """

    start: float = 0.0
    end: float = 0.15

    def __post_init__(self) -> None:
        _check_span(self, "Clamp")


def _check_span(support, kind: str) -> None:
    start = check.finite_float("start", support.start, "m")
    end = check.finite_float("end", support.end, "m")
    if not 0.0 <= start < end:
        raise ValueError(f"`{kind}.start` and `{kind}.end` must satisfy 0 <= start < end (in m); "
                         f"got start = {start:.6g} m, end = {end:.6g} m")
    object.__setattr__(support, "start", start)
    object.__setattr__(support, "end", end)


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class SlicedBat:
    """The bat cut into slices, with its mass and stiffness: ``M x'' = -K x`` (Eqs. 3, 7, 8).

    Attributes
    ----------
    bat : Bat
    scheme, sampling : str
    n_slices : int
    slice_length : float
        dz = L/N, m.
    z : ndarray, shape (N,)
        Slice centres (i + 1/2) dz, m.
    slice_mass, slice_rotary_inertia : ndarray, shape (N,)
        m_i in kg and J_i in kg m^2.
    face_z, face_area, face_area_moment : ndarray, shape (N - 1,)
        Positions (m), areas (m^2) and area moments (m^4) of the inner faces.
    mass_diagonal : ndarray, shape (2N,)
        Interleaved diagonal of M: [m_0, J_0, m_1, J_1, ...].
    stiffness : scipy.sparse.csr_matrix, shape (2N, 2N)
        K, interleaved; N/m, N and N m per unit displacement or rotation. Each access returns a new
        matrix on read-only arrays (``K *= 4`` raises; ``K = 4 * K`` makes a new one): the frozen
        object cannot be changed through it.
    fixed : ndarray of bool, shape (2N,)
        Unknowns held at zero by a :class:`Clamp`.
    support : Grip, Clamp or None
    """

    bat: Bat
    scheme: str
    sampling: str
    n_slices: int
    slice_length: float
    z: np.ndarray = check.frozen_field()
    slice_mass: np.ndarray = check.frozen_field()
    slice_rotary_inertia: np.ndarray = check.frozen_field()
    face_z: np.ndarray = check.frozen_field()
    face_area: np.ndarray = check.frozen_field()
    face_area_moment: np.ndarray = check.frozen_field()
    mass_diagonal: np.ndarray = check.frozen_field()
    stiffness: sparse.csr_matrix = check.frozen_field()
    fixed: np.ndarray = check.frozen_field()
    support: Grip | Clamp | None = None

    @property
    def is_free(self) -> bool:
        """True for a free-free bat (no grip or clamp): it then has two rigid-body modes."""
        return self.support is None

    def rigid_modes(self) -> np.ndarray:
        """Translation and rotation about the centre of mass, mass-normalised, shape (2, 2N).

        Row 0 is y_i = c, phi_i = 0; row 1 is y_i = c (z_i - z_cm), phi_i = -c (a rigid turn: pure
        bending has phi = -dy/dz). Both are exact null vectors of K, left and right, in both schemes.
        """
        n = self.n_slices
        z_cm = float(np.sum(self.slice_mass * self.z) / np.sum(self.slice_mass))
        translation = np.zeros(2 * n)
        translation[0::2] = 1.0
        rotation = np.zeros(2 * n)
        rotation[0::2] = self.z - z_cm
        rotation[1::2] = -1.0
        modes = np.stack([translation, rotation])
        norms = np.sqrt(np.einsum("kj,j,kj->k", modes, self.mass_diagonal, modes))
        return modes / norms[:, None]


def slice_bat(bat: Bat, n_slices: int = 75, *, scheme: str = "paper", sampling: str = "centre",
              support: Grip | Clamp | None = None) -> SlicedBat:
    """Cut ``bat`` into ``n_slices`` slices and assemble M and K from face forces and torques.

    Parameters
    ----------
    bat : Bat
        Its point masses (:meth:`batlab.geometry.Bat.with_point_mass`) are lumped onto the two slices whose centres
        bracket each one, in the lever ratio: the slices' total mass and first moment stay exact (the
        end slice takes a mass within half a slice of an end).
    n_slices : int, default 75
        N >= 4 (the paper: 75).
    scheme : {"paper", "consistent", "printed-9a"}, default "paper"
        Which shear strain the face forces use (see the module notes).
    sampling : {"centre", "upper-face"}, default "centre"
        Where the profile is sampled for slice mass and inertia (see the module notes).
    support : Grip, Clamp or None, default None
        How the handle is held; None is the paper's free bat.

    Returns
    -------
    SlicedBat

    Raises
    ------
    ValueError
        For ``n_slices`` outside 4 to :data:`MAX_SLICES` (the message estimates the memory), an
        unknown scheme or sampling, or a support off the bat.
    TypeError
        If ``bat`` is not a Bat (e.g. a NormalModes: the message says ``modes.bat``).

    Warns
    -----
    UnitWarning
        For a density below 50 kg/m^3 (g/cm^3?), a Young's modulus below 1e8 Pa or a shear modulus
        below 1e7 Pa (GPa?).

    Examples
    --------
    >>> import numpy as np, batlab as bl
    >>> sliced = bl.slice_bat(bl.van_zandt_bat(), 75)
    >>> rigid = sliced.rigid_modes()
    >>> force = sliced.stiffness @ rigid.T          # K times a rigid motion: no force
    >>> print(bool(np.abs(force).max() < 1e-9 * abs(sliced.stiffness).max()))
    True
    """
    n = _check_slicing(bat, n_slices, scheme, sampling, support)
    return _slice(bat, n, scheme, sampling, support)


def _slice(bat: Bat, n: int, scheme: str, sampling: str, support: Grip | Clamp | None) -> SlicedBat:
    """:func:`slice_bat` on checked arguments (batlab's own calls, which have checked them already).

    Besides the public fields, the SlicedBat built here carries K's rows as :func:`_face_rows` gives
    them, as the private ``_rows`` (frozen), so that the eigen-solvers can build the band they need
    without the CSR matrix; a SlicedBat made any other way has none and they read ``stiffness``.
    """
    length = bat.length
    dz = length / n
    edges = np.arange(n + 1.0)  # np.linspace(0, L, n + 1): the same numbers, without its overhead
    edges *= dz
    edges[-1] = length
    faces, slices = _stacked_sections(bat, edges, sampling)  # A_j, A_j R_j^2/4; m_i, J_i
    # kappa S A_j (Eq. 1a) and Y A_j R_j^2/4 (Eq. 6)
    stiffnesses = np.array([[bat.shear_coefficient * bat.shear_modulus], [bat.youngs_modulus]]) * faces
    rows = _face_rows(stiffnesses, dz, scheme)
    if scheme == "printed-9a":
        kappa_s_area = stiffnesses[0]
        rows[1:-1, 0, 1] += kappa_s_area[1:] - kappa_s_area[:-1]  # see _printed_9a_defect
    centres = edges[:-1] + edges[1:]
    centres *= 0.5
    if bat.point_masses:
        slices = _with_point_masses(slices, bat.point_masses, centres, dz)
    if support is not None:
        _add_grip(rows, support, centres, dz, length)
    # every array in one immutable buffer (check.frozen of each, in one copy); M's diagonal
    # interleaves m_i and J_i
    (edges, centres, faces, slices, mass_diagonal, rows) = check.frozen_together(
        edges, centres, faces, slices, slices.T.reshape(-1), rows)
    sliced = check.new_frozen(
        SlicedBat, bat=bat, scheme=scheme, sampling=sampling, n_slices=n, slice_length=dz,
        z=centres, slice_mass=slices[0], slice_rotary_inertia=slices[1], face_z=edges[1:-1],
        face_area=faces[0], face_area_moment=faces[1], mass_diagonal=mass_diagonal,
        stiffness=check.deferred(_banded_csr, rows),  # built when first read
        fixed=_no_unknowns_fixed(n) if support is None else check.frozen(
            _clamped_unknowns(support, centres, length)), support=support)
    object.__setattr__(sliced, "_rows", rows)
    return sliced


def _with_point_masses(slices: np.ndarray, point_masses, centres: np.ndarray, dz: float) -> np.ndarray:
    """Slice masses m_i (kg) and rotary inertias J_i (kg m^2), shape (2, N), with the bat's point masses
    lumped onto them (a new array: the bare bat's is left alone). M stays diagonal and positive.

    The lumping (the lever rule). A point mass m at z between two slice centres z_a <= z <= z_b =
    z_a + dz goes to those two slices, m_a = m (z_b - z)/dz and m_b = m (z - z_a)/dz. K's null space,
    the rigid motions y_i = a + b z_i, phi_i = -b, is M's business only through the kinetic energy,
    which for the point mass is m (a + b z)^2/2 and for its lumps (m_a (a + b z_a)^2 + m_b (a + b
    z_b)^2)/2: equal in a^2 (m_a + m_b = m: the mass) and in a b (m_a z_a + m_b z_b = m z: the first
    moment, so the centre of mass and the rigid rotation's axis are exact), and above it in b^2 by
    m (z - z_a)(z_b - z) b^2/2 (the second moment, about any point): at most m dz^2/4, zero at a
    slice centre, O(dz^2) like the slices' own lumping of the bat's mass at their centres. Removing it
    would need a negative rotary inertia -m (z - z_a)(z_b - z) on the phi unknowns; for 50 g on a
    handle slice at N = 75 (J_i ~ 1e-7 kg m^2, the excess up to 1.7e-6 kg m^2) that makes M
    indefinite, so it stays. Beyond the outermost centre (within dz/2 of an end) no positive split
    reaches z: the whole mass goes to the end slice, which moves the centre of mass by at most
    m (dz/2)/(M + m), falling as 1/N. A point mass adds no rotary inertia of its own (a point).

    (Where the elastic modes meet the mass properties of the bat, :mod:`batlab.recoil` takes M, the
    centre of mass and I from the :class:`~batlab.geometry.Bat` itself, exactly.)
    """
    lumped = np.array(slices, dtype=float)  # a copy
    n = centres.size
    for point in point_masses:
        s = (point.at - centres[0]) / dz  # the point in slice-centre steps from centre 0
        a = min(max(int(math.floor(s)), 0), n - 2)  # centres a and a + 1 bracket it
        t = min(max(s - a, 0.0), 1.0)  # beyond the end centres: all on the end slice
        lumped[0, a] += point.mass * (1.0 - t)
        lumped[0, a + 1] += point.mass * t
    return lumped


#: The most slices :func:`slice_bat` accepts. Measured on a shared 2-core machine: at N = 100000 the
#: paper scheme's 20 modes take about 20 s and 0.5 GB (the consistent scheme about 6 s, 0.3 GB), both growing in
#: proportion to N; and the mode-3 frequency has stopped converging there (round-off, which grows with
#: N, outweighs the O(N^-2) discretisation error), so more slices buy nothing.
MAX_SLICES = 100_000
_BYTES_PER_SLICE = 4.5e3  # measured peak memory of a paper-scheme solve per slice, bytes


def _checked_slice_count(n_slices) -> int:
    """``n_slices`` as an int in [4, MAX_SLICES], or raise with the memory it would need."""
    n = check.whole_number("n_slices", n_slices, 4)
    if n > MAX_SLICES:
        raise ValueError(f"`n_slices` must satisfy 4 <= n_slices <= {MAX_SLICES} (at {MAX_SLICES} "
                         f"slices a solve takes about 20 s and 0.5 GB, and round-off stops the "
                         f"convergence); got {n}, which would need about "
                         f"{n * _BYTES_PER_SLICE / 2**30:.3g} GiB")
    return n


def _check_slicing(bat, n_slices, scheme, sampling, support) -> int:
    """Checked slice count; checks the rest and warns about unit slips in the bat's material."""
    check.instance("bat", bat, Bat)
    n = _checked_slice_count(n_slices)
    check.choice("scheme", scheme, SCHEMES)
    check.choice("sampling", sampling, SAMPLINGS)
    if support is not None and not isinstance(support, (Grip, Clamp)):
        raise TypeError(f"`support` must be None, a batlab.Grip or a batlab.Clamp; got {support!r}")
    check.bat_material(bat)
    return n


# --------------------------------------------------------------------------------------------------
# Assembly, vectorised over slices: the profile is evaluated once, at every point any section needs.
def _stacked_sections(bat: Bat, edges: np.ndarray, sampling: str) -> tuple[np.ndarray, np.ndarray]:
    """Face areas A_j (m^2) and area moments A_j R_j^2/4 (m^4), shape (2, N - 1), and slice masses
    m_i (kg) and rotary inertias J_i (kg m^2), shape (2, N), of ``bat`` cut at ``edges`` (see
    :func:`_profile_sections`)."""
    inner = bat._inner
    return _stacked_profile_sections(bat.profile_z, bat._outer.coefficients,
                                     None if inner.is_zero else inner.coefficients, bat.density,
                                     edges, sampling)


def _sections(bat: Bat, edges: np.ndarray, sampling: str):
    """Face areas (m^2) and area moments (m^4), slice masses m_i (kg) and rotary inertias J_i (kg m^2)
    of ``bat`` cut at ``edges`` (see :func:`_profile_sections`)."""
    faces, slices = _stacked_sections(bat, edges, sampling)
    return faces[0], faces[1], slices[0], slices[1]


def _profile_sections(profile_z: np.ndarray, outer: np.ndarray, inner: np.ndarray | None, density: float,
                      edges: np.ndarray, sampling: str):
    """Face areas (m^2) and area moments (m^4), slice masses m_i (kg) and rotary inertias J_i (kg m^2)
    (see :func:`_stacked_profile_sections`)."""
    faces, slices = _stacked_profile_sections(profile_z, outer, inner, density, edges, sampling)
    return faces[0], faces[1], slices[0], slices[1]


def _stacked_profile_sections(profile_z: np.ndarray, outer: np.ndarray, inner: np.ndarray | None,
                              density: float, edges: np.ndarray, sampling: str):
    """Face areas (m^2) and area moments (m^4), shape (2, N - 1), and slice masses m_i (kg) and
    rotary inertias J_i (kg m^2), shape (2, N).

    The profile is given by the knots ``profile_z`` (m) and the PPoly coefficients of its outer and
    inner (None: solid) PCHIP radii (the bat's own interpolants, evaluated without their checks). It
    is evaluated once for all the sections: at the inner faces and, for ``"centre"`` sampling, at the
    7-point Gauss-Legendre nodes of every piece of every slice (each slice split at the profile's
    knots, as :func:`batlab.geometry.integrate_over_intervals` does, so the quadrature is exact for
    the PCHIP interpolant: A R^2/4 is of degree 12 <= 13 on each piece); for ``"upper-face"`` at the
    upper faces.
    """
    if sampling == "upper-face":  # the paper's A_i: the face above slice i (the barrel end for the last)
        sections = np.stack(_area_and_moment(outer, inner, *_local(profile_z, edges[1:])))
        return sections[:, :-1], (density * (edges[1] - edges[0])) * sections
    intervals, powers, weights, starts = _quadrature_layout(profile_z, edges)
    squares = _squares(outer, intervals, powers)  # R^2 and R^4, shape (2, 8, pieces)
    if inner is not None:
        squares -= _squares(inner, intervals, powers)
    sums = np.einsum("gp,sgp->sp", weights, squares)  # each piece's integrals of R^2 and R^4
    slices = np.add.reduceat(sums, starts, axis=1)
    slices *= (density * _AREA_FACTORS)[:, None]  # of rho pi R^2 and rho pi R^4/4
    return _AREA_FACTORS[:, None] * squares[:, 0, starts[1:]], slices  # faces: their pieces' ends


def _quadrature_layout(profile_z: np.ndarray, edges: np.ndarray):
    """Where :func:`_profile_sections` evaluates the profile; cached for the standard cut (see
    :func:`_layout_of`)."""
    if edges[0] == 0.0 and edges[-1] == profile_z[-1] and edges.size <= _LAYOUT_CACHE_SLICES + 1:
        return _cached_layout(edges.size - 1, profile_z.tobytes())
    return _layout_of(profile_z, edges)


_LAYOUT_CACHE_SLICES = 2000


@functools.lru_cache(maxsize=32)
def _cached_layout(n: int, profile: bytes):
    profile_z = np.frombuffer(profile)
    length = profile_z[-1]
    edges = np.arange(n + 1.0)
    edges *= length / n
    edges[-1] = length
    return tuple(check.frozen(part) for part in _layout_of(profile_z, edges))


def _layout_of(profile_z: np.ndarray, edges: np.ndarray):
    """The pieces of the slices between ``edges`` split at the profile's knots: each piece's
    profile interval, the powers t^3, t^2, t, 1 (shape (4, 8, pieces)) of the offsets t (m) into it
    of its lower end (row 0 of axis 1) and of its 7 Gauss nodes (rows 1-7), the quadrature weights
    of those 8 points (m: the Gauss weights times the piece's half-length; 0 for its lower end),
    shape (8, pieces), and the first piece of each slice."""
    interior = profile_z[1:-1]
    knots = interior  # the knots strictly between the ends, when the ends are the profile's
    if not (profile_z[0] == edges[0] and profile_z[-1] == edges[-1]):
        knots = profile_z[(profile_z > edges[0]) & (profile_z < edges[-1])]
    # the pieces: each slice split at the knots (a knot on a face makes a piece of length 0, which
    # adds nothing, and the face's value is taken from it: no need to drop it)
    points = np.concatenate([edges, knots])
    points.sort()
    left = points[:-1]
    half = points[1:] - left
    half *= 0.5
    intervals = interior.searchsorted(left, side="right")  # each piece lies in one interval
    nodes = np.empty((_GAUSS_NODES.size + 1, left.size))
    np.subtract(left, profile_z[intervals], out=nodes[0])
    np.multiply(_NODES_FROM_LOWER_END, half, out=nodes[1:])
    nodes[1:] += nodes[0]
    powers = np.empty((4,) + nodes.shape)  # for a PPoly's coefficients c[0..3] of t^3 ... t^0
    powers[3] = 1.0
    powers[2] = nodes
    np.multiply(nodes, nodes, out=powers[1])
    np.multiply(powers[1], nodes, out=powers[0])
    weights = np.multiply.outer(_WEIGHTS_AFTER_FIRST, half)
    return intervals, powers, weights, points.searchsorted(edges[:-1])


#: A = pi R^2 and A R^2/4 = pi R^4/4 from R^2 and R^4 (for a hollow section, of the differences).
_AREA_FACTORS = np.array([np.pi, np.pi / 4.0])


#: 1 + x_g at the 7 Gauss nodes x_g, a column: a piece's nodes lie (1 + x_g) h above its lower end.
_NODES_FROM_LOWER_END = (1.0 + _GAUSS_NODES)[:, None]
#: The Gauss weights for rows 1-7 of :func:`_profile_sections`'s nodes (row 0 is not a node).
_WEIGHTS_AFTER_FIRST = np.concatenate([[0.0], _GAUSS_WEIGHTS])


def _squares(coefficients: np.ndarray, intervals: np.ndarray, powers: np.ndarray) -> np.ndarray:
    """R^2 and R^4 of a PCHIP radius (PPoly ``coefficients``) at the offsets t into the profile
    ``intervals`` of the pieces whose powers ``powers`` = (t^3, t^2, t, 1) :func:`_layout_of` gives
    (shape (4, m, pieces)), stacked: shape (2, m, pieces)."""
    radius = np.einsum("kgp,kp->gp", powers, np.take(coefficients, intervals, axis=1))
    squares = np.empty((2,) + radius.shape)
    np.multiply(radius, radius, out=squares[0])
    np.multiply(squares[0], squares[0], out=squares[1])
    return squares


def _piece_intervals(profile_z: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Profile interval k of each z: z_k <= z < z_{k+1}, the last one closed (as scipy's PPoly)."""
    return np.searchsorted(profile_z[1:-1], z, side="right")


def _local(profile_z: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Profile interval k of each z (z_k <= z < z_{k+1}, the last one closed, as scipy's PPoly) and
    the offset z - z_k, m."""
    intervals = _piece_intervals(profile_z, z)
    return intervals, z - profile_z[intervals]


def _area_and_moment(outer: np.ndarray, inner: np.ndarray | None, intervals: np.ndarray,
                     offsets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A = pi (R_o^2 - R_i^2) in m^2 and A R^2/4 = pi (R_o^4 - R_i^4)/4 in m^4 at offsets (m) into the
    profile intervals ``intervals`` (``offsets`` may have a leading axis of points per interval),
    from the PPoly coefficients of the outer and inner (None: solid) radii.

    The radii are evaluated by Horner's rule on the coefficients in one pass: the values of
    :meth:`Bat.area` and :meth:`Bat.area_moment`, to round-off.
    """
    outer_squared = _cubic(outer, intervals, offsets) ** 2
    if inner is None:
        return np.pi * outer_squared, np.pi * (outer_squared * outer_squared) / 4.0
    inner_squared = _cubic(inner, intervals, offsets) ** 2
    return (np.pi * (outer_squared - inner_squared),
            np.pi * (outer_squared * outer_squared - inner_squared * inner_squared) / 4.0)


def _cubic(coefficients: np.ndarray, intervals: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """sum_m c[m, k] t^(3 - m) at offset t (m) into interval k: a scipy PPoly's value (``offsets`` may
    have a leading axis of points per interval: the coefficients are taken once per interval)."""
    c3, c2, c1, c0 = np.take(coefficients, intervals, axis=1)
    value = c3 * offsets
    value += c2
    value *= offsets
    value += c1
    value *= offsets
    value += c0
    return value


def _face_rows(stiffnesses: np.ndarray, dz: float, scheme: str) -> np.ndarray:
    """K's rows, slice by slice: ``rows[i, a, c] = K[2i + a, 2(i - 1) + c]``, shape (N, 2, 6).

    K is assembled face by face from the shear force (Eqs. 1-3), shear torque (Eq. 8) and bending
    torque (Eqs. 4-7) of each inner face. Face j couples the unknowns
    ``u = [y_j, phi_j, y_{j+1}, phi_{j+1}]``. Its shear strain is ``gamma_j = g_s . u`` with
    ``g_s = [-1/dz, 1, 1/dz, 0]`` (paper) or ``[-1/dz, 1/2, 1/dz, 1/2]`` (consistent), and its shear
    force F_j = kappa S A_j gamma_j acts on u as ``-dz F_j g_c`` with the consistent ``g_c`` (+F_j on
    y_j, -F_j on y_{j+1}, -(dz/2) F_j on both rotations). So the face's block of K is
    ``dz kappa S A_j g_c g_s^T``, symmetric only when g_s = g_c. The bending torque
    M_j = Y I_j (phi_{j+1} - phi_j)/dz adds ``dz Y I_j g_b g_b^T`` with ``g_b = [0, -1/dz, 0, 1/dz]``.
    Slice i's two rows collect the lower half of face i - 1's block and the upper half of face i's.
    """
    faces = np.zeros((4, stiffnesses.shape[1] + 1))  # of the faces below and above each slice
    faces[0::2, 1:] = stiffnesses
    faces[1::2, :-1] = stiffnesses
    return (faces.T @ _row_pattern(dz, "consistent" if scheme == "consistent" else "paper")
            ).reshape(-1, 2, 6)


@functools.lru_cache(maxsize=64)
def _row_pattern(dz: float, scheme: str) -> np.ndarray:
    """``A/dz + B + C dz`` of :func:`_row_patterns`, shape (4, 12)."""
    inverse, constant, linear = _ROW_PATTERNS[scheme]
    return check.frozen(inverse * (1.0 / dz) + constant + linear * dz)


def _row_patterns(scheme: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The matrices A, B, C of shape (4, 12) with ``rows[i] = f_i @ (A/dz + B + C dz)``, where
    ``f_i = [kappa S A, kappa S A, Y I, Y I]`` of the faces below and above slice i (see
    :func:`_face_rows`).

    With ``u = [-1, 0, 1, 0]``, ``g_c = u/dz + v`` and ``g_s = u/dz + w`` (v = [0, 1/2, 0, 1/2];
    w = [0, 1, 0, 0] for the paper, v for the consistent scheme) and ``g_b = b/dz``
    (b = [0, -1, 0, 1]), a face's shear block ``dz g_c g_s^T`` is
    ``u u^T/dz + (u w^T + v u^T) + dz v w^T`` and its bending block ``dz g_b g_b^T = b b^T/dz``; u
    and v, w have no common entry, so each entry of a block is one of the three terms.
    """
    u, b = np.array([-1.0, 0.0, 1.0, 0.0]), np.array([0.0, -1.0, 0.0, 1.0])
    v = np.array([0.0, 0.5, 0.0, 0.5])
    w = v if scheme == "consistent" else np.array([0.0, 1.0, 0.0, 0.0])
    shear = (np.outer(u, u), np.outer(u, w) + np.outer(v, u), np.outer(v, w))
    bending = (np.outer(b, b), np.zeros((4, 4)), np.zeros((4, 4)))
    patterns = []
    for s_block, b_block in zip(shear, bending):
        pattern = np.zeros((4, 2, 6))
        pattern[0, :, 0:4] = s_block[2:4]  # kappa S A of the face below: its block's lower rows
        pattern[1, :, 2:6] = s_block[0:2]  # of the face above: its upper rows
        pattern[2, :, 0:4] = b_block[2:4]
        pattern[3, :, 2:6] = b_block[0:2]
        patterns.append(check.frozen(pattern.reshape(4, 12)))
    return tuple(patterns)


_ROW_PATTERNS = {scheme: _row_patterns(scheme) for scheme in ("paper", "consistent")}


def _add_grip(rows: np.ndarray, support, centres: np.ndarray, dz: float, length: float) -> None:
    """Add a :class:`Grip`'s diagonal springs on the slices whose centres lie in the grip (in place);
    a :class:`Clamp` adds nothing here (it fixes unknowns instead), but its span is checked."""
    held = _held(support, centres, length)
    if isinstance(support, Grip):
        rows[held, 0, 2] += support.stiffness * dz
        rows[held, 1, 3] += support.rotational_stiffness * dz


def _banded_csr(rows: np.ndarray) -> sparse.csr_matrix:
    """The CSR matrix whose row 2i + a holds ``rows[i, a, c]`` in column 2(i - 1) + c (shape (2N, 2N)).

    Every row keeps its full band (6 entries, 4 in the end slices' rows) with explicit zeros, so the
    pattern depends on N alone.
    """
    n = rows.shape[0]
    indices, indptr = _band_pattern(n)
    return check.frozen_csr(check.frozen(_csr_data(rows)), indices, indptr, (2 * n, 2 * n))


def _csr_data(rows: np.ndarray) -> np.ndarray:
    """The entries of :func:`_banded_csr`, row by row."""
    return np.concatenate([rows[0, :, 2:].ravel(), rows[1:-1].ravel(), rows[-1, :, :4].ravel()])


@functools.lru_cache(maxsize=16)
def _band_pattern(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Column indices and row pointers of :func:`_banded_csr`'s pattern for N slices (int32, frozen:
    every matrix of N slices shares them)."""
    size = 2 * n
    inner = 2 * np.arange(n - 2)[:, None, None] + np.zeros((1, 2, 1), dtype=int) + np.arange(6)
    indices = np.concatenate([np.tile(np.arange(4), 2), inner.ravel(), np.tile(np.arange(4) + size - 4, 2)])
    lengths = np.full(size, 6)
    lengths[[0, 1, -2, -1]] = 4
    indptr = np.concatenate([[0], np.cumsum(lengths)])
    return check.frozen(indices.astype(np.int32)), check.frozen(indptr.astype(np.int32))


#: Half-bandwidth of K in the interleaved unknowns.
BANDWIDTH = 3


def _band_of_rows(rows: np.ndarray) -> np.ndarray:
    """K in LAPACK's general band layout, ``band[3 + i - j, j] = K[i, j]``, shape (7, 2N), from its
    rows as :func:`_face_rows` gives them (``rows[i, a, c] = K[2i + a, 2(i - 1) + c]``)."""
    n = rows.shape[0]
    band = np.zeros((2 * BANDWIDTH + 1, 2 * n))
    for a in (0, 1):
        for c in range(6):  # K[2i + a, 2i - 2 + c] sits in band row 5 + a - c, column 2i - 2 + c
            first = 1 if c < 2 else 0  # slice 0 has no lower neighbour, slice N - 1 no upper one
            last = n - 1 if c >= 4 else n
            band[5 + a - c, 2 * first - 2 + c:2 * last - 2 + c:2] = rows[first:last, a, c]
    return band


@functools.lru_cache(maxsize=16)
def _no_unknowns_fixed(n: int) -> np.ndarray:
    """The ``fixed`` mask of a free or gripped bat of N slices: all False (frozen, so shared)."""
    return check.frozen(np.zeros(2 * n, dtype=bool))


def grip_damping_matrix(sliced: SlicedBat) -> sparse.csr_matrix:
    """The hands' damping matrix C of ``M x'' + C x' + K x = f``, interleaved, N s/m per unknown.

    Parameters
    ----------
    sliced : SlicedBat
        From :func:`slice_bat`; its ``support`` says how the handle is held.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (2N, 2N)
        Diagonal: ``Grip.damping * dz`` on the transverse unknown y_i of every slice whose centre lies
        in the grip, zero elsewhere (and everywhere for a free or clamped bat). Units N s/m.

    Notes
    -----
    Each held slice feels the viscous force ``-c dz y_i'`` (c = ``Grip.damping``, N s/m^2), the
    dashpot beside the grip's spring ``-k dz y_i``. In modal coordinates ``Psi^T C Psi`` is not
    diagonal: the hands couple the modes.

    Examples
    --------
    >>> import batlab as bl
    >>> from batlab.beam import grip_damping_matrix
    >>> rod = bl.Bat.uniform(length=1.0, radius=0.03, density=700.0,
    ...                      youngs_modulus=1.2e10, shear_modulus=8.8e8)
    >>> grip = bl.Grip(start=0.0, end=0.2, stiffness=1e5, damping=1e3)
    >>> damping = grip_damping_matrix(bl.slice_bat(rod, 10, support=grip))
    >>> print(damping.diagonal()[:6].round(1), round(damping.sum(), 1))   # 2 slices of 0.1 m held
    [100.   0. 100.   0.   0.   0.] 200.0
    """
    check.instance("sliced", sliced, SlicedBat)
    n = sliced.n_slices
    diagonal = np.zeros(2 * n)
    support = sliced.support
    if isinstance(support, Grip):
        held = _held(support, sliced.z, sliced.bat.length)
        diagonal[0::2][held] = support.damping * sliced.slice_length
    return sparse.csr_matrix(sparse.diags(diagonal))


def _clamped_unknowns(support, centres: np.ndarray, length: float) -> np.ndarray:
    fixed = np.zeros(2 * centres.size, dtype=bool)
    if isinstance(support, Clamp):
        held = _held(support, centres, length)
        fixed[0::2][held] = True
        fixed[1::2][held] = True
    return fixed


def _held(support, centres: np.ndarray, length: float) -> np.ndarray:
    kind = type(support).__name__
    if support.end > length:
        raise ValueError(f"`{kind}.end` must lie on the bat (end <= {length:.4g} m, the bat's length); "
                         f"got end = {support.end:.6g} m")
    held = (centres >= support.start) & (centres <= support.end)
    if not held.any():
        raise ValueError(f"the {kind} over {support.start:.4g}-{support.end:.4g} m holds no slice "
                         "centre; widen it or use more slices")
    return held


def _frozen(array: np.ndarray) -> np.ndarray:
    return check.frozen(np.asarray(array))


def shear_cutoff_hz(bat: Bat, radius: float | None = None) -> float:
    """Shear cut-off frequency sqrt(4 kappa S/(rho R^2))/(2 pi), Hz, for a section of radius R (m).

    Above about this frequency the paper scheme's eigenvalues turn complex.

    Parameters
    ----------
    bat : Bat
        Supplies kappa, S and rho.
    radius : float, optional
        R, m; default the bat's largest radius.

    Returns
    -------
    float
    """
    check.instance("bat", bat, Bat)
    r = float(np.max(bat.outer_radius)) if radius is None else check.positive_float("radius", radius,
                                                                                      "m")
    return math.sqrt(4.0 * bat.shear_coefficient * bat.shear_modulus / (bat.density * r**2)) / (2 * math.pi)
