"""Normal modes of the sliced bat: ``K Psi = omega^2 M Psi`` (Eqs. 10-11).

The paper writes ``H Psi = -omega^2 Psi`` with ``H = -M^{-1} K``. Modes are counted as in the paper:
modes 1 and 2 are the rigid translation and rotation of the free bat (0 Hz), mode 3 is the first
bending mode. Arrays are 0-based, so mode q is row ``q - 1``.

How the modes are found (M is diagonal, so everything works on the scaled ``A = M^{-1/2} K M^{-1/2}``,
banded with half-bandwidth 3 in the interleaved unknowns, in O(N) memory):

* ``"consistent"``: A is symmetric. Up to 200 unknowns, all its eigenvalues come from LAPACK's banded
  solver (dsbevd, no vectors) and the wanted eigenvectors from inverse iteration with a banded LU at
  those eigenvalues, every mode in one LAPACK call (the shifted matrices stacked along the diagonal
  of one band). Beyond, shift-invert Lanczos (ARPACK ``eigsh``) with a banded Cholesky factor.
* ``"paper"``: A is not symmetric. Ritz approximations from the lowest modes of its symmetric part
  (found as above; beyond 200 unknowns those of the same bat cut into fewer slices, interpolated,
  then improved by two two-sided shift-invert steps with one banded LU) are refined by two-sided
  Rayleigh-quotient iteration with a banded LU (LAPACK dgbtrf/dgbtrs, all modes stacked in one
  call), which gives right and left eigenvectors together and stops when a further step could only
  move the vectors by round-off; small problems use a dense solver. When a shift lands on an
  eigenvalue so exactly that the LU meets a zero pivot, that pivot is replaced by one of the order of
  round-off, which turns the next solve into the extraction of the (left and right) null vector. Above about the shear cut-off the
  paper's H has complex eigenvalue pairs; only the real modes below the first complex one are returned.

Rigid modes: for a free bat the exact null space of K is known (translation, and rotation about the
discrete centre of mass, with phi = -1), left and right, in both schemes. The solver's two lowest
eigenvalues are checked to be zero to round-off, then the modes are replaced by these exact vectors at
exactly 0 Hz, so they are clean translation and rotation rather than an arbitrary mixture.

Two numberings, one meaning each: ``modes.mode(q)`` takes the paper's number q (1 and 2 the rigid
modes of a free bat), ``modes.bending(k)`` the bending number k (k = 1 the first bending mode, the
paper's mode 3 for a free bat); both give a :class:`Mode`.

Normalisation: right vectors are mass-normalised, ``Psi_q^T M Psi_q = 1`` (so y is in m/sqrt(kg));
left vectors ``W_q`` satisfy ``W_p^T M Psi_q = delta_pq``; for the symmetric scheme W = Psi. Each mode's
sign makes the displacement at the barrel end positive.

===========  ========================  ============  ==========
symbol       name                      unit          paper
===========  ========================  ============  ==========
omega_q      ``angular_frequencies``   rad/s         Eq. (10)
f_q          ``frequencies_hz``        Hz            Table I
y_i          ``displacement``          m/sqrt(kg)    Eq. (14)
phi_i        ``rotation``              rad/sqrt(kg)  Eq. (9b)
===========  ========================  ============  ==========
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np
import scipy.linalg as linalg
from scipy.linalg import lapack
import scipy.sparse.linalg as sparse_linalg
import scipy.sparse as sparse

from . import _validate as check
from .beam import Clamp, Grip, SlicedBat, _band_of_rows, _checked_slice_count, slice_bat
from .geometry import Bat

__all__ = ["Mode", "NormalModes", "normal_modes", "modes_of"]

_DENSE_LIMIT = 40  # unknowns at or below which a dense solver is simply faster
_BANDWIDTH = 3  # half-bandwidth of K in the interleaved unknowns [y0, phi0, y1, phi1, ...]
_EIGENVALUES_LIMIT = 200  # unknowns up to which all eigenvalues come from dsbevd (O(n^2)), then Lanczos
_BANDED_VECTORS_LIMIT = 800  # unknowns up to which many modes (over a third) come from dsbevx
_WARM_MOVE = 0.5  # largest move of a starting quotient, as a share of the gap, for a warm start
_SHIFT_INVERT_STEPS = 2  # two-sided shift-invert steps before the refinement, large N (see below)
_STACKED_COLUMNS = 500_000  # columns of one stacked banded LU (10 rows of doubles: 40 MB)
_INVERSE_STEPS = 2  # inverse-iteration solves per eigenvector at an eigenvalue accurate to round-off
_MAX_ITERATIONS = 8  # two-sided Rayleigh-quotient steps per mode (3-4 suffice from the Ritz values)
_DENSE_FALLBACK_LIMIT = 1000  # unknowns up to which a failed refinement falls back to dense eig
_COMPLEX_TOLERANCE = 1e-7  # |Im lambda| / |lambda| above which an eigenvalue counts as complex
_RIGID_TOLERANCE = 1e-6  # |lambda_rigid| / lambda_first_elastic below which a mode counts as rigid


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class Mode:
    """One normal mode: its two numbers, its frequency and its shape (from :meth:`NormalModes.mode`
    or :meth:`NormalModes.bending`).

    Attributes
    ----------
    number : int
        The paper's 1-based mode number q (1 and 2 the rigid modes of a free bat, 3 the first
        bending mode).
    bending_number : int
        k: 1 for the first bending mode, 2 for the second, ...; 0 for a rigid mode. For a held bat
        (no rigid modes) k = q.
    frequency_hz : float
        f_q, Hz.
    angular_frequency : float
        omega_q = 2 pi f_q, rad/s.
    z : ndarray, shape (n_slices,)
        Slice centres, m from the knob.
    displacement, rotation : ndarray, shape (n_slices,)
        The right mode shape: y in m and phi in rad per sqrt(kg) of modal mass (Eq. 14).

    Examples
    --------
    >>> import batlab as bl
    >>> rod = bl.Bat.uniform(length=1.0, radius=0.005, density=700.0,
    ...                      youngs_modulus=1.2e10, shear_modulus=8.8e8)
    >>> first = bl.normal_modes(rod, 200, n_bending=2, scheme="consistent").bending(1)
    >>> print(first.number, first.bending_number, first.nodes().round(3))
    3 1 [0.224 0.776]
    """

    number: int
    bending_number: int
    frequency_hz: float
    angular_frequency: float
    z: np.ndarray = check.frozen_field()
    displacement: np.ndarray = check.frozen_field()
    rotation: np.ndarray = check.frozen_field()

    def nodes(self) -> np.ndarray:
        """Positions where the displacement crosses zero, m from the knob, ascending (interpolated
        linearly between slice centres)."""
        return _zero_crossings(self.z, self.displacement)


def _zero_crossings(z: np.ndarray, shape: np.ndarray) -> np.ndarray:
    """Where ``shape`` (values at the points ``z``) changes sign, interpolated linearly."""
    crossing = np.flatnonzero(np.sign(shape[:-1]) * np.sign(shape[1:]) < 0)
    left, right = shape[crossing], shape[crossing + 1]
    return z[crossing] + (z[crossing + 1] - z[crossing]) * left / (left - right)


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class NormalModes:
    """The lowest normal modes of a sliced bat.

    Mode numbers in methods are the paper's, 1-based (1 and 2 rigid for a free bat, 3 the first
    bending mode); arrays are 0-based, so mode q is row ``q - 1``. :meth:`bending` counts the
    bending modes alone (k = 1 the first), :meth:`mode` by the paper's number.

    Attributes
    ----------
    sliced : SlicedBat
        The slicing, mass and stiffness the modes belong to.
    frequencies_hz : ndarray, shape (n_modes,)
        f_q in Hz, ascending.
    angular_frequencies : ndarray, shape (n_modes,)
        omega_q = 2 pi f_q in rad/s.
    displacement, rotation : ndarray, shape (n_modes, n_slices)
        Right mode shapes: y in m and phi in rad per sqrt(kg) of modal mass (mass-normalised).
    left_displacement, left_rotation : ndarray, shape (n_modes, n_slices)
        Left (adjoint) mode shapes W with ``W_p^T M Psi_q = delta_pq``; equal to the right ones for
        the symmetric scheme. A force f_i on the slices drives mode q with ``sum_i W_q,i f_i``.
    """

    sliced: SlicedBat
    frequencies_hz: np.ndarray = check.frozen_field()
    angular_frequencies: np.ndarray = check.frozen_field()
    displacement: np.ndarray = check.frozen_field()
    rotation: np.ndarray = check.frozen_field()
    left_displacement: np.ndarray = check.frozen_field()
    left_rotation: np.ndarray = check.frozen_field()

    @property
    def bat(self) -> Bat:
        """The bat."""
        return self.sliced.bat

    @property
    def scheme(self) -> str:
        """``"paper"`` or ``"consistent"``."""
        return self.sliced.scheme

    @property
    def n_slices(self) -> int:
        """Number of slices N."""
        return self.sliced.n_slices

    @property
    def n_modes(self) -> int:
        """Number of modes held."""
        return int(self.frequencies_hz.size)

    @property
    def n_rigid(self) -> int:
        """Number of rigid-body modes: 2 for a free bat, 0 for a held one."""
        return 2 if self.sliced.is_free else 0

    @property
    def n_bending(self) -> int:
        """Number of bending (elastic) modes held: ``n_modes - n_rigid``."""
        return self.n_modes - self.n_rigid

    @property
    def bending_frequencies_hz(self) -> np.ndarray:
        """Frequencies of the bending modes alone, Hz, shape (n_bending,): ``bending_frequencies_hz[k
        - 1]`` is bending mode k (the paper's mode k + 2 for a free bat)."""
        return self.frequencies_hz[self.n_rigid:]

    @property
    def z(self) -> np.ndarray:
        """Slice centres, m, shape (n_slices,)."""
        return self.sliced.z

    def mode(self, number: int) -> Mode:
        """The mode with the paper's number ``number`` (1 and 2 rigid for a free bat) as a :class:`Mode`.

        Parameters
        ----------
        number : int
            q, 1 <= q <= n_modes.

        Returns
        -------
        Mode
        """
        row = self.index(number)
        return Mode(number=row + 1, bending_number=max(row + 1 - self.n_rigid, 0),
                    frequency_hz=float(self.frequencies_hz[row]),
                    angular_frequency=float(self.angular_frequencies[row]), z=self.z,
                    displacement=self.displacement[row], rotation=self.rotation[row])

    def bending(self, k: int) -> Mode:
        """Bending mode ``k`` (k = 1 the first bending mode: the paper's mode 3 for a free bat).

        Parameters
        ----------
        k : int
            1 <= k <= n_bending.

        Returns
        -------
        Mode

        Raises
        ------
        ValueError
            For k outside 1 ... n_bending: the message says how many bending modes were computed
            and how to get more.

        Examples
        --------
        >>> import batlab as bl
        >>> modes = bl.normal_modes(bl.van_zandt_bat(), n_bending=6)
        >>> print(modes.n_modes, [round(modes.bending(k).frequency_hz) for k in (1, 6)])
        8 [146, 2748]
        """
        if isinstance(k, (bool, np.bool_)) or not isinstance(k, (int, np.integer)):
            raise TypeError(f"bending mode number `k` must be a whole number; got {k!r}")
        if not 1 <= k <= self.n_bending:
            raise ValueError(
                f"bending mode number `k` must satisfy 1 <= k <= {self.n_bending} (k = 1 is the "
                f"first bending mode): these modes hold {self.n_bending} bending modes (n_modes = "
                f"{self.n_modes}, {self.n_rigid} of them rigid); got k = {k}. Compute more with "
                f"bl.normal_modes(bat, n_bending={max(int(k), 1)})")
        return self.mode(int(k) + self.n_rigid)

    def index(self, mode: int) -> int:
        """Row of ``mode`` (1-based, the paper's numbering) in the arrays; raises if out of range."""
        return check.whole_number("mode", mode, 1, self.n_modes) - 1

    def nodes(self, mode: int) -> np.ndarray:
        """Positions where mode ``mode``'s displacement crosses zero, m, interpolated between slices.

        Parameters
        ----------
        mode : int
            The paper's 1-based mode number (1, 2 rigid; 3 the first bending mode).

        Returns
        -------
        ndarray
            Node positions from the knob, ascending.

        Examples
        --------
        >>> import batlab as bl
        >>> rod = bl.Bat.uniform(length=1.0, radius=0.005, density=700.0,
        ...                      youngs_modulus=1.2e10, shear_modulus=8.8e8)
        >>> print(bl.normal_modes(rod, 200, 4, scheme="consistent").nodes(3).round(3))
        [0.224 0.776]
        """
        return _zero_crossings(self.z, self.displacement[self.index(mode)])


def normal_modes(bat: Bat, n_slices: int = 75, n_modes: int | None = None, *,
                 n_bending: int | None = None, scheme: str = "paper", sampling: str = "centre",
                 support: Grip | Clamp | None = None) -> NormalModes:
    """The lowest ``n_modes`` normal modes of ``bat`` cut into ``n_slices`` slices (Eqs. 10-11).

    Parameters
    ----------
    bat : Bat
        The bat (a :class:`batlab.Bat`).
    n_slices : int, default 75
        N >= 4 (the paper: 75).
    n_modes : int, optional
        How many modes, counting the two rigid ones of a free bat, as the paper does (its 20 are
        the two rigid modes and 18 bending modes); at most 2N. Default 20 (when ``n_bending`` is not
        given either).
    n_bending : int, optional
        Or how many bending modes, k = 1 ... n_bending (the rigid modes of a free bat come on
        top): ``n_bending=6`` is "the first six bending modes". Give ``n_modes`` or ``n_bending``,
        not both.
    scheme : {"paper", "consistent"}, default "paper"
        The paper's face forces (non-symmetric H) or the energy-consistent variant (symmetric K).
    sampling : {"centre", "upper-face"}, default "centre"
        Where the profile is sampled for the slices' mass (see :func:`batlab.slice_bat`).
    support : Grip, Clamp or None, default None
        None for the paper's free bat.

    Returns
    -------
    NormalModes

    Raises
    ------
    ValueError
        For a bad argument; more slices than :data:`batlab.beam.MAX_SLICES` or modes whose shapes
        would need more than 2 GiB (estimated first); when the paper scheme has fewer than
        ``n_modes`` real modes; or when the modes are lost in round-off (moduli or proportions so
        extreme that the first bending eigenvalue is below 10 eps of the largest stiffness-to-mass
        ratio: it would come out as 0 Hz or NaN).
    TypeError
        If ``bat`` is not a Bat (e.g. a NormalModes: the message says ``modes.bat``).

    Examples
    --------
    Free-free Euler-Bernoulli rod (slender): f_3 = (4.7300407449)^2/(2 pi) sqrt(Y I/(rho A L^4)).

    >>> import numpy as np, batlab as bl
    >>> rod = bl.Bat.uniform(length=1.0, radius=0.002, density=700.0,
    ...                      youngs_modulus=1.2e10, shear_modulus=8.8e8)
    >>> modes = bl.normal_modes(rod, 300, 4, scheme="consistent")
    >>> exact = 4.7300407449**2 / (2 * np.pi) * np.sqrt(1.2e10 * 0.002**2 / 4 / 700.0)
    >>> print(modes.frequencies_hz[:2], f"{modes.frequencies_hz[2] / exact:.3f}")
    [0. 0.] 1.000
    """
    check.instance("bat", bat, Bat)
    check.choice("scheme", scheme, ("paper", "consistent"))
    n = _checked_slice_count(n_slices)
    if n_modes is not None and n_bending is not None:
        raise TypeError("normal_modes() takes `n_modes` (rigid modes counted, as the paper) or "
                        f"`n_bending` (bending modes alone), not both; got n_modes = {n_modes!r} "
                        f"and n_bending = {n_bending!r}")
    if n_bending is not None:
        rigid = 2 if support is None else 0
        n_modes = rigid + check.whole_number("n_bending", n_bending, 1, 2 * n - rigid,
                                             why=f"2 unknowns per slice x {n} slices, {rigid} rigid")
    count = check.whole_number("n_modes", 20 if n_modes is None else n_modes, 1, 2 * n,
                               why=f"2 unknowns per slice x {n} slices")
    _check_memory(n, count)
    sliced = slice_bat(bat, n, scheme=scheme, sampling=sampling, support=support)
    return modes_of(sliced, count)


#: Bytes per stored number and vector for the memory estimate: the solvers hold about 8 arrays of
#: 2N x n_modes doubles (scaled, right and left vectors, the embedded and the returned copies).
_BYTES_PER_MODE_ENTRY = 8 * 8


def _check_memory(n_slices: int, n_modes: int) -> None:
    """Refuse a request whose mode shapes alone would not fit (estimated before any work)."""
    estimate = _BYTES_PER_MODE_ENTRY * 2 * n_slices * n_modes
    check.memory("n_modes", n_modes, estimate,
                 f"{n_modes} modes of {2 * n_slices} unknowns (n_slices = {n_slices}); ask for fewer "
                 "modes or slices")


def _check_solvable(sliced: SlicedBat, band: np.ndarray, mass: np.ndarray) -> None:
    """Before the solve: a SlicedBat whose stiffness-to-mass ratios (``band[3]``, the diagonal of the
    scaled matrix) are finite and whose masses ``mass`` (M's diagonal) are positive."""
    if not (np.isfinite(band[_BANDWIDTH]).all() and (mass > 0.0).all()):
        with np.errstate(divide="ignore", invalid="ignore"):
            ratios = np.abs(sliced.stiffness.diagonal()) / mass
        raise ValueError("the stiffness-to-mass ratios of this sliced bat overflow double precision "
                         f"(largest {np.nanmax(ratios):.3g} 1/s^2): check the units of its density "
                         f"({sliced.bat.density:.3g} kg/m^3) and moduli")


def _check_resolved(modes: NormalModes, largest: float) -> NormalModes:
    """After the solve: refuse modes lost in round-off (e.g. Y/S = 1e-12, or a rod 1e5 times longer
    than thick), which would come out as 0 Hz or NaN rather than as an answer.

    A symmetric eigen-solver's absolute error is about eps times the matrix norm, here about the
    largest stiffness-to-mass ratio of the slices, ``largest`` (1/s^2, max |K_ii|/M_ii). A free
    bat's first elastic eigenvalue omega_3^2 below 10 eps of that ratio is then indistinguishable
    from the round-off of the rigid modes' zeros.
    (The bound is pessimistic for these graded banded matrices: at N = 3000 a slender rod sits at
    1.7e5 eps and still converges; only a truly lost spectrum trips it.)
    """
    squared = modes.angular_frequencies**2
    bat = modes.sliced.bat
    lost = not np.all(np.isfinite(squared))
    if modes.n_rigid and modes.n_modes > 2:
        lost = lost or not squared[2] > 10.0 * np.finfo(float).eps * largest
    if lost:
        slenderness = bat.length / float(np.max(bat.outer_radius))
        raise ValueError(
            f"the normal modes of {bat.name!r} are lost in round-off: its first bending eigenvalue "
            f"({squared[min(2, squared.size - 1)]:.3g} rad^2/s^2) is not above 10 eps times its largest "
            f"stiffness-to-mass ratio ({largest:.3g} 1/s^2). Its youngs_modulus/shear_modulus = "
            f"{bat.youngs_modulus / bat.shear_modulus:.3g} and length/radius = {slenderness:.3g} "
            "must not be extreme (real bats: 2-50 and 25-60): check the units of the moduli")
    return modes


def modes_of(sliced: SlicedBat, n_modes: int) -> NormalModes:
    """The lowest ``n_modes`` modes of an already sliced bat (see :func:`normal_modes`).

    Parameters
    ----------
    sliced : SlicedBat
        From :func:`batlab.slice_bat`.
    n_modes : int
        How many modes, counting the rigid ones of a free bat; at most the unknowns not held by a
        Clamp.

    Returns
    -------
    NormalModes
    """
    check.instance("sliced", sliced, SlicedBat)
    fixed = sliced.fixed
    count = check.whole_number("n_modes", n_modes, 1, int(fixed.size - np.count_nonzero(fixed)),
                               why="the unknowns not held by a Clamp")
    _check_memory(sliced.n_slices, count)
    scaled = _Scaled(sliced)
    if sliced.scheme == "consistent":
        eigenvalues, right = _symmetric_lowest(scaled.band, count, _shift(sliced), scaled.rigid)
        left = right
    else:
        eigenvalues, right, left = _nonsymmetric_lowest(scaled.band, count, sliced)
    return _assemble(scaled, eigenvalues, right, left)


class _Scaled:
    """A SlicedBat's scaled matrix ``band`` = M^-1/2 K M^-1/2 on the unknowns a Clamp leaves free
    (band storage), checked to be finite, with what goes with it: ``mass`` (M's diagonal), ``free``
    (mask of the free unknowns, None when all are), ``root_mass`` (M^1/2 on them), ``largest`` (max
    |K_ii|/M_ii, 1/s^2) and, for a free bat, ``rigid``: its exact rigid modes in the scaled unknowns,
    orthonormal, shape (2N, 2) (None for a held bat).

    Built from K's rows, which :func:`batlab.slice_bat` keeps with the SlicedBat (no CSR matrix),
    else from ``stiffness``.
    """

    __slots__ = ("sliced", "mass", "free", "root_mass", "band", "largest", "rigid")

    def __init__(self, sliced: SlicedBat):
        self.sliced = sliced
        self.mass = mass = sliced.mass_diagonal
        fixed = sliced.fixed
        rows = sliced.__dict__.get("_rows")
        with np.errstate(divide="ignore", invalid="ignore"):  # refused just below
            if not fixed.any():
                self.free, self.root_mass = None, np.sqrt(mass)
                self.band = (_scaled_band_of_rows(rows, self.root_mass) if rows is not None else
                             _scaled_band(sliced.stiffness, ~fixed, self.root_mass))
            else:
                self.free = ~fixed
                self.root_mass = np.sqrt(mass[self.free])
                self.band = _scaled_band(sliced.stiffness, self.free, self.root_mass)
        _check_solvable(sliced, self.band, mass)
        self.largest = float(np.abs(self.band[_BANDWIDTH]).max())
        self.rigid = _scaled_rigid_modes(sliced, self.root_mass) if sliced.is_free else None


def _assemble(scaled: _Scaled, eigenvalues: np.ndarray, right: np.ndarray,
              left: np.ndarray) -> NormalModes:
    """NormalModes from eigenpairs of the scaled matrix: unscaled, exact rigid modes, normalised.

    ``left is right`` for the symmetric scheme: its left vectors are the right ones (one array)."""
    sliced, root_mass, mass = scaled.sliced, scaled.root_mass, scaled.mass
    symmetric = left is right
    right = _embed(right / root_mass[:, None], scaled.free)
    left = right if symmetric else _embed(left / root_mass[:, None], scaled.free)  # M^1/2 W / M
    if sliced.is_free:
        eigenvalues, right, left = _exact_rigid_modes(eigenvalues, right, left, mass, scaled)
    right, left = _normalise(right, None if symmetric else left, mass)
    omega = np.sqrt(np.clip(eigenvalues, 0.0, None))
    arrays = [omega / (2 * np.pi), omega, right[0::2].T, right[1::2].T]
    if not symmetric:
        arrays += [left[0::2].T, left[1::2].T]
    arrays = check.frozen_together(*arrays)
    frequencies, omega, displacement, rotation = arrays[:4]
    left_displacement, left_rotation = (displacement, rotation) if symmetric else arrays[4:]
    return _check_resolved(check.new_frozen(
        NormalModes, sliced=sliced, frequencies_hz=frequencies, angular_frequencies=omega,
        displacement=displacement, rotation=rotation, left_displacement=left_displacement,
        left_rotation=left_rotation), scaled.largest)


def _modes_near(sliced: SlicedBat, previous: NormalModes) -> NormalModes | None:
    """The modes of ``sliced`` refined from those of a nearby bat, or None if that is not safe.

    For a sequence of close bats (an optimiser's steps): the previous modes, as unknowns of the new
    scaled matrix, are Ritz vectors good to about the change; their two-sided Rayleigh quotients start
    the same refinement as :func:`modes_of` (:func:`_refine_band`), which then converges in one or two
    steps. Refused (None: compute afresh) unless the slicing is the same, every starting quotient lies
    within half its gap to the neighbouring modes from the previous eigenvalue, and every refined
    eigenvalue within a quarter of that gap from its start: then each mode is the continuation of the
    previous one, and the set is still the lowest ``n_modes``. (Checked against a fresh solve on every
    step of Nelder-Mead design runs: the refined modes agreed to 1e-9 even with a whole gap allowed.)
    """
    old = previous.sliced
    if (old.n_slices != sliced.n_slices or old.scheme != sliced.scheme
            or not np.array_equal(old.fixed, sliced.fixed) or old.is_free != sliced.is_free):
        return None
    scaled = _Scaled(sliced)
    band, root_mass, free = scaled.band, scaled.root_mass, scaled.free
    first = previous.n_rigid
    right = _interleave(previous.displacement, previous.rotation)
    left = _interleave(previous.left_displacement, previous.left_rotation)
    if free is not None:
        right, left = right[free], left[free]
    right *= root_mass[:, None]
    left *= root_mass[:, None]
    if first:  # this bat's own rigid modes (a new length or mass moves them)
        right[:, :first] = left[:, :first] = scaled.rigid[:, :first]
    start = (np.einsum("ij,ij->j", left, _band_matvec(band, right)) / np.einsum("ij,ij->j", left, right))
    before = previous.angular_frequencies ** 2
    if before.size == first:
        return None
    gaps = _gaps(before, first)
    if not np.all(np.abs(start[first:] - before[first:]) < _WARM_MOVE * gaps):
        return None
    try:
        values, right, left = _refine_band(band, start, right, left, sliced.is_free)
    except _NotConverged:
        return None
    if not np.all(np.abs(values[first:] - start[first:]) < 0.25 * gaps):
        return None
    if sliced.scheme == "consistent":
        left = right  # the symmetric scheme's left vectors are the right ones
    return _assemble(scaled, values, right, left)


def _interleave(displacement: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """Columns [y_0, phi_0, y_1, phi_1, ...] of mode shapes given as rows, shape (2N, n_modes)."""
    vectors = np.empty((2 * displacement.shape[1], displacement.shape[0]))
    vectors[0::2], vectors[1::2] = displacement.T, rotation.T
    return vectors


# --------------------------------------------------------------------------------------------------
# Band storage. A banded matrix A of half-bandwidth 3 is kept as ``band[3 + i - j, j] = A[i, j]``, shape
# (7, n), zero outside the matrix: LAPACK's general band layout (kl = ku = 3). Rows 0-3 are then the
# upper band of a symmetric matrix as dsbevd and dpbtrf take it.
def _scaled_band(stiffness: sparse.spmatrix, free: np.ndarray, root_mass: np.ndarray) -> np.ndarray:
    """``M^-1/2 K M^-1/2`` on the free unknowns, in band storage, from the CSR stiffness."""
    csr = sparse.csr_matrix(stiffness)
    rows = np.repeat(np.arange(csr.shape[0]), np.diff(csr.indptr))
    columns, data = csr.indices, csr.data
    if not free.all():
        keep = free[rows] & free[columns]
        renumber = np.cumsum(free) - 1
        rows, columns, data = renumber[rows[keep]], renumber[columns[keep]], data[keep]
    offsets = rows - columns
    if offsets.size and np.abs(offsets).max() > _BANDWIDTH:
        raise ValueError(f"the stiffness must be banded (half-bandwidth {_BANDWIDTH} in the interleaved "
                         f"unknowns); got an entry {np.abs(offsets).max()} off the diagonal")
    band = np.zeros((2 * _BANDWIDTH + 1, root_mass.size))
    np.add.at(band, (_BANDWIDTH + offsets, columns), data / (root_mass[rows] * root_mass[columns]))
    return band


def _scaled_band_of_rows(rows: np.ndarray, root_mass: np.ndarray) -> np.ndarray:
    """``M^-1/2 K M^-1/2`` in band storage from K's rows as :func:`batlab.slice_bat` keeps them (see
    :func:`batlab.beam._band_of_rows`) and ``root_mass`` = M^1/2, shape (2N,): entry (3 + i - j, j)
    is K[i, j] / (M_i M_j)^1/2."""
    size = root_mass.size
    inverse = np.zeros(size + 2 * _BANDWIDTH)  # 1/M^1/2, padded with zeros beyond the matrix
    np.divide(1.0, root_mass, out=inverse[_BANDWIDTH:-_BANDWIDTH])
    band = _band_of_rows(rows)
    band *= inverse[_band_row_index(size)]  # 1/M_i^1/2 of each entry's row i = j + (row - 3)
    band *= inverse[_BANDWIDTH:-_BANDWIDTH]
    return band


@functools.lru_cache(maxsize=16)
def _band_row_index(size: int) -> np.ndarray:
    """Index into the padded 1/M^1/2 of :func:`_scaled_band_of_rows` of each band entry's row."""
    return _ro(np.arange(size)[None, :] + np.arange(2 * _BANDWIDTH + 1)[:, None])


def _band_matvec(band: np.ndarray, x: np.ndarray, transpose: bool = False) -> np.ndarray:
    """A x (or A^T x) for A in band storage and x of shape (n,) or (n, k)."""
    coefficients = band if x.ndim == 1 else band[:, :, None]
    y = coefficients[_BANDWIDTH] * x
    for offset in range(1, _BANDWIDTH + 1):
        lower, upper = coefficients[_BANDWIDTH + offset], coefficients[_BANDWIDTH - offset]
        if transpose:  # (A^T x)_j = sum_i A[i, j] x_i = sum_o band[3 + o, j] x_{j + o}
            y[:-offset] += lower[:-offset] * x[offset:]
            y[offset:] += upper[offset:] * x[:-offset]
        else:
            y[offset:] += lower[:-offset] * x[:-offset]
            y[:-offset] += upper[offset:] * x[offset:]
    return y


def _symmetric_part(band: np.ndarray) -> np.ndarray:
    """(A + A^T)/2 in band storage."""
    symmetric = band.copy()
    for offset in range(1, _BANDWIDTH + 1):
        mean = 0.5 * (band[_BANDWIDTH - offset, offset:] + band[_BANDWIDTH + offset, :-offset])
        symmetric[_BANDWIDTH - offset, offset:] = mean
        symmetric[_BANDWIDTH + offset, :-offset] = mean
    return symmetric


def _band_to_dense(band: np.ndarray) -> np.ndarray:
    size = band.shape[1]
    dense = np.zeros((size, size))
    for offset in range(-_BANDWIDTH, _BANDWIDTH + 1):
        if offset >= 0:
            rows = np.arange(offset, size)
            dense[rows, rows - offset] = band[_BANDWIDTH + offset, :size - offset]
        else:
            rows = np.arange(size + offset)
            dense[rows, rows - offset] = band[_BANDWIDTH + offset, -offset:]
    return dense


def _band_to_csc(band: np.ndarray) -> sparse.csc_matrix:
    size = band.shape[1]
    offsets = np.arange(-_BANDWIDTH, _BANDWIDTH + 1)
    # dia_matrix stores data[k, j] = A[j - offsets[k], j], which is band[3 - offsets[k], j]
    return sparse.csc_matrix(sparse.dia_matrix((band[_BANDWIDTH - offsets], offsets),
                                               shape=(size, size)))


def _round_off(band: np.ndarray) -> float:
    """An absolute eigenvalue round-off scale for the scaled matrix, (rad/s)^2."""
    return 1e3 * np.finfo(float).eps * float(np.abs(band[_BANDWIDTH]).max())


# --------------------------------------------------------------------------------------------------
# Banded LU of several shifted copies at once: A - s_k I for k = 1..m stacked along the diagonal of
# one band of order m n (the copies do not touch: band storage is zero outside each matrix), so that
# one dgbtrf and one dgbtrs do every mode's inverse-iteration or Rayleigh-quotient step.
class _StackedLU:
    """LU factors (LAPACK dgbtrf, partial pivoting) of ``A - s_k I`` for each shift s_k."""

    def __init__(self, band: np.ndarray, shifts: np.ndarray):
        size, count = band.shape[1], shifts.size
        columns = np.empty((count, size, 3 * _BANDWIDTH + 1))  # column-major band: one row per column
        columns[:, :, :_BANDWIDTH] = 0.0  # room for the fill-in of the row exchanges
        columns[:, :, _BANDWIDTH:] = band.T[None, :, :]
        columns[:, :, 2 * _BANDWIDTH] -= shifts[:, None]
        stacked = columns.reshape(count * size, 3 * _BANDWIDTH + 1).T  # Fortran-ordered, no copy
        self.size, self.count = size, count
        self.lu, self.pivots, info = lapack.dgbtrf(stacked, _BANDWIDTH, _BANDWIDTH, overwrite_ab=1)
        if info < 0:
            raise ValueError(f"dgbtrf: argument {-info} is invalid")
        if info > 0:
            # A pivot that is exactly zero: that shift is an eigenvalue to the last bit. Replace the
            # pivot by one of the order of round-off in A: the next solve then amplifies the null
            # vector (right with A, left with A^T) by ~1/eps over everything else, and normalising
            # extracts it (LAPACK's dstein treats a zero pivot of inverse iteration the same way).
            pivots = self.lu[2 * _BANDWIDTH]
            pivots[pivots == 0.0] = np.finfo(float).eps * float(np.abs(band).max())

    def solve(self, vectors: np.ndarray, transpose: bool = False) -> np.ndarray:
        """Solve each copy's system for its right-hand side ``vectors[k]`` (shape (m, n), one row per
        copy; a single row of shape (n,) serves every copy); rows normalised to unit 2-norm."""
        stacked = np.broadcast_to(vectors, (self.count, self.size)).ravel()
        solution = _band_solve(self, stacked, 1 if transpose else 0).reshape(self.count, self.size)
        return solution / np.linalg.norm(solution, axis=1)[:, None]


# --------------------------------------------------------------------------------------------------
def _symmetric_lowest(band: np.ndarray, count: int, shift: float,
                      rigid: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Lowest eigenpairs of a symmetric banded matrix (band storage), orthonormal vectors.

    Small matrices: every eigenvalue from LAPACK's banded dsbevd (O(n^2), no vectors), then the
    wanted vectors by two steps of inverse iteration at those eigenvalues (all modes in one stacked
    LU). ``rigid`` (orthonormal columns, the exact null vectors of a free bat in the scaled
    unknowns) stands for the two lowest, zero to round-off: inverse iteration cannot separate a
    degenerate pair. Large matrices: Lanczos in shift-invert mode (ARPACK ``eigsh``) around
    ``shift`` (small, negative), with a banded Cholesky factor of A - shift I, O(n) per step; a fixed
    start vector keeps results reproducible. Many modes of a small matrix: LAPACK's dsbevx
    (``eig_banded``) with vectors.
    """
    size = band.shape[1]
    upper = np.ascontiguousarray(band[:_BANDWIDTH + 1])
    if size <= _BANDED_VECTORS_LIMIT and count > size // 3:
        return linalg.eig_banded(upper, lower=False, select="i", select_range=(0, count - 1),
                                 check_finite=False)
    if size > _EIGENVALUES_LIMIT:
        return _shift_invert_lanczos(band, count, shift)
    values = lapack.dsbevd(upper, compute_v=0)[0][:count]
    first = 0 if rigid is None else min(rigid.shape[1], count)
    vectors = np.empty((size, count))
    vectors[:, :first] = rigid[:, :first] if first else vectors[:, :0]
    vectors[:, first:] = _inverse_iteration(band, values[first:], _INVERSE_STEPS)
    return values, vectors


def _scaled_rigid_modes(sliced: SlicedBat, root_mass: np.ndarray | None = None) -> np.ndarray | None:
    """The exact rigid modes of a free bat in the scaled unknowns M^1/2 x, orthonormal, (2N, 2):
    M^1/2 times :meth:`SlicedBat.rigid_modes` (translation and rotation about the discrete centre of
    mass, M-orthonormal, so orthonormal here; ``root_mass`` = M^1/2 if known). None for a held bat."""
    if not sliced.is_free:
        return None
    if root_mass is None:
        root_mass = np.sqrt(sliced.mass_diagonal)
    return sliced.rigid_modes().T * root_mass[:, None]


def _inverse_iteration(band: np.ndarray, values: np.ndarray, steps: int) -> np.ndarray:
    """Eigenvectors at (accurate) eigenvalues ``values``: ``steps`` inverse-iteration solves each,
    from fixed generic start vectors (one per mode), shape (n, len(values))."""
    vectors = np.empty((values.size, band.shape[1]))
    for chunk in _chunks(band.shape[1], values.size):
        factors = _StackedLU(band, values[chunk])
        solution = _start_block(band.shape[1], values.size)[chunk]
        for _ in range(steps):
            solution = factors.solve(solution)
        vectors[chunk] = solution
    return vectors.T


@functools.lru_cache(maxsize=32)
def _start_block(size: int, count: int) -> np.ndarray:
    """``count`` fixed, generic start vectors, rows of shape (count, size), read-only (deterministic,
    so results are reproducible; cached because they are a function of the shape alone)."""
    block = np.cos(np.outer(0.618 + 0.0137 * np.arange(count), np.arange(size) + 1.0))
    block.setflags(write=False)
    return block


def _chunks(size: int, count: int) -> list[slice]:
    """Groups of modes whose stacked LU holds at most ``_STACKED_COLUMNS`` columns (~40 MB)."""
    step = max(1, _STACKED_COLUMNS // size)
    return [slice(start, min(start + step, count)) for start in range(0, count, step)]


def _shift_invert_lanczos(band: np.ndarray, count: int, shift: float,
                          tolerance: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    size = band.shape[1]
    shifted = np.array(band[:_BANDWIDTH + 1])
    shifted[_BANDWIDTH] -= shift
    factor, info = lapack.dpbtrf(shifted)
    if info == 0:  # positive definite (always for K - shift M with K >= 0): Cholesky
        inverse = sparse_linalg.LinearOperator((size, size), dtype=float,
                                               matvec=lambda x: lapack.dpbtrs(factor, x)[0])
    else:  # the paper's symmetric part need not be semi-definite: a banded LU then
        factors = _StackedLU(band, np.array([shift]))
        inverse = sparse_linalg.LinearOperator((size, size), dtype=float, matvec=lambda x: lapack.dgbtrs(
            factors.lu, _BANDWIDTH, _BANDWIDTH, x.ravel(), factors.pivots)[0])
    operator = sparse_linalg.LinearOperator((size, size), dtype=float,
                                            matvec=lambda x: _band_matvec(band, x.ravel()))
    values, vectors = sparse_linalg.eigsh(operator, k=count, sigma=shift, which="LM", OPinv=inverse,
                                          v0=_start_vector(size), tol=tolerance)
    order = np.argsort(values)
    return values[order], _orthonormal(vectors[:, order])


def _shift(sliced: SlicedBat) -> float:
    """A negative shift of the order of the lowest bending eigenvalues, (rad/s)^2.

    -Y <I>/(rho <A> L^4), the Euler-Bernoulli frequency unit squared of the mean section: below every
    eigenvalue (so never singular, even with rigid modes) and near the lowest elastic ones.
    """
    bat = sliced.bat
    mean_area_moment = float(np.mean(sliced.face_area_moment))
    mean_area = float(np.mean(sliced.face_area))
    return -bat.youngs_modulus * mean_area_moment / (bat.density * mean_area * bat.length**4)


def _start_vector(size: int) -> np.ndarray:
    """A fixed, generic start vector (deterministic, so results are reproducible)."""
    return np.cos((np.arange(size) + 1.0) * 0.618)


def _orthonormal(vectors: np.ndarray) -> np.ndarray:
    """Orthonormalise columns (a degenerate pair, like the rigid modes, comes out non-orthogonal)."""
    q, r = np.linalg.qr(vectors)
    return q * np.sign(np.diag(r))[None, :]


def _nonsymmetric_lowest(band: np.ndarray, count: int,
                         sliced: SlicedBat) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lowest real eigenpairs of the paper's non-symmetric matrix, right and left vectors."""
    size = band.shape[1]
    subspace = min(size, count + max(8, count // 2))
    if size <= _DENSE_LIMIT or subspace >= size - 2:
        return _dense_nonsymmetric(band, count, sliced)
    basis, estimates = _ritz_basis(band, subspace, sliced)
    if size > _EIGENVALUES_LIMIT:  # shift-invert steps, two-sided: then one refinement pass suffices
        values, right, left = _shift_invert_ritz(band, basis, _middle_shift(estimates, count))
    else:
        values, right, left = _ritz(band, basis)
    try:
        return _refine_band(band, *_lowest_real(values, right, left, count, band, sliced),
                            sliced.is_free)
    except (_NotConverged, ValueError):  # near the shear cut-off: decide exactly, never from Ritz values
        if size <= _DENSE_FALLBACK_LIMIT:
            return _dense_nonsymmetric(band, count, sliced)
        values, right = _arnoldi(band, count, _shift(sliced))
        values, right, _ = _lowest_real(values, right, right, count, band, sliced)
        return _refine_band(band, values, right, right.copy(), sliced.is_free)


def _arnoldi(band: np.ndarray, count: int, shift: float):
    """The eigenpairs nearest ``shift`` (ARPACK, shift-invert Arnoldi with a sparse LU)."""
    scaled = _band_to_csc(band)
    k = min(count + 2, scaled.shape[0] - 2)
    values, vectors = sparse_linalg.eigs(scaled, k=k, sigma=shift, which="LM",
                                         v0=_start_vector(scaled.shape[0]))
    return values, vectors


def _dense_nonsymmetric(band, count, sliced):
    values, left, right = linalg.eig(_band_to_dense(band), left=True, right=True)
    return _lowest_real(values, right, left, count, band, sliced)


def _lowest_real(values, right, left, count, band, sliced):
    """Sort by real part and keep the lowest ``count``; raise if a complex pair comes first."""
    order = np.argsort(values.real)
    values, right, left = values[order], right[:, order], left[:, order]
    round_off = _round_off(band)
    real = np.abs(values.imag) <= _COMPLEX_TOLERANCE * np.abs(values) + round_off
    n_real = int(np.argmin(real)) if not real.all() else real.size
    if n_real < count:
        first = np.sqrt(abs(values[n_real])) / (2 * np.pi)
        raise ValueError(
            f"`n_modes` must be at most {n_real} for the paper scheme at n_slices = "
            f"{sliced.n_slices}: its H has complex (growing) eigenvalue pairs from about "
            f"{first:.0f} Hz, above the shear cut-off; got n_modes = {count}. Use fewer modes or "
            "scheme='consistent'")
    return values.real[:count], right.real[:, :count], left.real[:, :count]


class _NotConverged(RuntimeError):
    """Rayleigh-quotient refinement did not reach an eigenpair (e.g. near the shear cut-off)."""


def _ritz_basis(band: np.ndarray, subspace: int,
                sliced: SlicedBat) -> tuple[np.ndarray, np.ndarray]:
    """A basis close to the paper scheme's lowest ``subspace`` modes, shape (n, subspace), and
    estimates of their eigenvalues, (rad/s)^2, ascending: the basis is orthonormal up to
    ``_EIGENVALUES_LIMIT`` unknowns, and beyond, where :func:`_shift_invert_ritz` takes it, merely of
    independent columns (the interpolated coarse modes; no QR of the long basis).

    The paper's K and its transpose share the rigid null vectors, and its symmetric part is close to
    the consistent scheme's K, so the symmetric part's lowest eigenvectors span the paper scheme's
    lowest modes to about the difference of the two schemes. Up to ``_EIGENVALUES_LIMIT`` unknowns
    (or when fewer slices would not resolve them) they are computed here; beyond, those of the same
    bat cut into fewer slices (eight per mode, which resolves them), interpolated linearly onto the
    slice centres: as good a start for the refinement, for O(N) work instead of a Lanczos run on the
    large matrix (free bats only: a grip or clamp may hold no slice of the coarse cut).
    """
    size = band.shape[1]
    coarse_slices = max(8 * subspace, 100)
    if size <= _EIGENVALUES_LIMIT or 2 * coarse_slices > sliced.n_slices or not sliced.is_free:
        estimates, basis = _symmetric_lowest(_symmetric_part(band), subspace, _shift(sliced),
                                             _scaled_rigid_modes(sliced))
        return _orthonormal(basis), estimates
    coarse = _Scaled(slice_bat(sliced.bat, coarse_slices, scheme=sliced.scheme,
                               sampling=sliced.sampling, support=sliced.support))
    estimates, vectors = _symmetric_lowest(_symmetric_part(coarse.band), subspace,
                                           _shift(coarse.sliced), coarse.rigid)
    shapes = _embed(vectors / coarse.root_mass[:, None], coarse.free)  # y, phi interleaved
    fine = np.empty((2 * sliced.n_slices, subspace))
    for row in (0, 1):  # y, then phi: linear in z between coarse centres (extrapolated at the ends)
        fine[row::2] = _interpolate(coarse.sliced.z, shapes[row::2], sliced.z)
    fine = fine[~sliced.fixed] * np.sqrt(sliced.mass_diagonal[~sliced.fixed])[:, None]
    return fine, estimates


def _interpolate(points: np.ndarray, values: np.ndarray, at: np.ndarray) -> np.ndarray:
    """Piecewise-linear interpolation of the columns of ``values`` (given at increasing ``points``)
    at ``at``, extrapolated linearly beyond the first and last points."""
    right = np.clip(np.searchsorted(points, at), 1, points.size - 1)
    share = (at - points[right - 1]) / (points[right] - points[right - 1])
    return values[right - 1] * (1.0 - share)[:, None] + values[right] * share[:, None]


def _ritz(band: np.ndarray, basis: np.ndarray):
    """Ritz values and right and left Ritz vectors of A in the orthonormal ``basis``."""
    projected = basis.T @ _band_matvec(band, basis)
    values, left, right = linalg.eig(projected, left=True, right=True)
    return values, basis @ right, basis @ left


def _shift_invert_ritz(band: np.ndarray, basis: np.ndarray, shift: float,
                       steps: int = _SHIFT_INVERT_STEPS):
    """Ritz values and right and left Ritz vectors of A after ``steps`` two-sided shift-invert steps
    from ``basis`` (n, p; independent columns), all with one banded LU of ``A - shift I``.

    A step takes right vectors V and left vectors W to ``(A - shift I)^-1 V`` and ``(A - shift
    I)^-T W`` and projects A obliquely (Petrov-Galerkin) on them: the pencil ``(W^T A V, W^T V)``,
    whose right and left eigenvectors give the next V and W. Each step multiplies the share of a mode
    j beyond the basis in the approximation of a wanted mode q by |lambda_q - shift| / |lambda_j -
    shift|, and the two-sided Ritz values err by the product of the left and right errors. The error
    of the basis (linear interpolation of coarse modes, :func:`_ritz_basis`) is mostly made of high
    modes, which the steps remove. Measured at N = 10,000 (van_zandt_bat, 20 modes, p = 30, shift
    at half the 20th eigenvalue): the Ritz values of the basis err by 7e-3 relative, after one step
    by 1e-5, after two by 3e-7, within the rule with which one pass of :func:`_refine_band` then
    stops (by a factor of 16 for the worst mode). A step costs about a third of a refinement pass:
    one LU instead of one per mode.
    """
    factors = _StackedLU(band, np.array([shift]))
    right = left = basis
    for _ in range(steps):
        right = _unit_columns(_band_solve(factors, right, 0))
        left = _unit_columns(_band_solve(factors, left, 1))
        projected = left.T @ _band_matvec(band, right)
        values, pencil_left, pencil_right = linalg.eig(projected, left.T @ right, left=True,
                                                       right=True)
        # real combinations of the basis (a complex pair gives its real and imaginary parts)
        right, left = right @ _real_columns(values, pencil_right), left @ _real_columns(values, pencil_left)
    return values, right, left


def _real_columns(values: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """Real vectors spanning the same space as the complex eigenvectors ``vectors`` of a real matrix
    (a complex pair, conjugate columns, gives its real and its imaginary part)."""
    return np.where((values.imag < 0.0)[None, :], vectors.imag, vectors.real)


def _middle_shift(estimates: np.ndarray, count: int) -> float:
    """A shift for :func:`_shift_invert_ritz`: the midpoint of the two estimated eigenvalues on
    either side of half the ``count``-th, (rad/s)^2. Wanted modes on both sides then converge at
    similar rates, and the shift stays about half a gap (several per cent there, while the estimates
    err by under 1 %) away from every eigenvalue, so no mode swamps the solved basis.
    """
    above = int(np.searchsorted(estimates, 0.5 * estimates[count - 1]))
    above = min(max(above, 1), estimates.size - 1)
    return 0.5 * float(estimates[above - 1] + estimates[above])


def _band_solve(factors: _StackedLU, block: np.ndarray, transpose: int) -> np.ndarray:
    """(A - s I)^-1 block (or its transpose's) with the LU of ``factors`` (one shift s, or several
    stacked), block (n, k) or (n,)."""
    solution, info = lapack.dgbtrs(factors.lu, _BANDWIDTH, _BANDWIDTH, block, factors.pivots,
                                   trans=transpose)
    if info != 0:
        raise ValueError(f"dgbtrs: argument {-info} is invalid")
    return solution


def _unit_columns(vectors: np.ndarray) -> np.ndarray:
    return vectors / np.sqrt(np.einsum("ij,ij->j", vectors, vectors))[None, :]


def _refine(scaled: sparse.spmatrix, values, right, left, free: bool):
    """Two-sided Rayleigh-quotient refinement of Ritz pairs of the sparse matrix ``scaled``.

    See :func:`_refine_band` (this takes the matrix as scipy sparse).
    """
    csr = sparse.csr_matrix(scaled)
    return _refine_band(_scaled_band(csr, np.ones(csr.shape[0], dtype=bool), np.ones(csr.shape[0])),
                        values, right, left, free)


def _refine_band(band: np.ndarray, values, right, left, free: bool):
    """Two-sided Rayleigh-quotient iteration on every mode at once, with a stacked banded LU.

    Converges cubically from the Ritz values; right and left vectors come out together. Rigid modes
    (the first two of a free bat) are skipped: they are replaced by the exact ones later. A mode is
    done when its Rayleigh quotient moves by less than 1e-12 relative or 1e-8 of its gap to the next
    mode (cubic convergence: the vectors of that step are then exact to round-off), or by less than
    what leaves the vectors at their round-off eps ||A|| / gap (large N, see the comment below); the
    tolerance has a floor at the round-off of a Rayleigh quotient. A shift that is an eigenvalue to
    the last bit makes a pivot exactly zero; :class:`_StackedLU` replaces it by one of the order of round-off, so that step
    still returns the null vectors of A - shift I, left and right (no step is ever skipped). Each pass
    factors only the modes not yet converged.
    """
    values, right, left = values.copy(), right.copy(), left.copy()
    first = 2 if free else 0
    active = np.arange(first, values.size)
    # A Rayleigh quotient w^T A v is computed with an error up to eps |w|^T |A| |v| <~ eps max row sum
    # of |A|: below 10 times that, a change of the shift is round-off, not progress.
    floor = 10.0 * np.finfo(float).eps * float(np.abs(band).sum(axis=0).max())
    products = np.empty_like(right)  # A v of each mode's latest v, for the final check
    for _ in range(_MAX_ITERATIONS):
        if not active.size:
            break
        v, w = np.empty((band.shape[1], active.size)), np.empty((band.shape[1], active.size))
        for chunk in _chunks(band.shape[1], active.size):
            factors = _StackedLU(band, values[active[chunk]])
            v[:, chunk] = factors.solve(right[:, active[chunk]].T).T
            w[:, chunk] = factors.solve(left[:, active[chunk]].T, transpose=True).T
        products[:, active] = _band_matvec(band, v)
        shifts = np.einsum("ij,ij->j", w, products[:, active]) / np.einsum("ij,ij->j", w, v)
        change = np.abs(shifts - values[active])
        values[active], right[:, active], left[:, active] = shifts, v, w
        # Done when the shift has stopped moving: the step just taken at the old shift shrank every
        # other eigenvector's share in v and w by |old shift - lambda_q| / gap_q ~ change / gap_q. At
        # change <= 1e-8 gap_q the shares were at most ~sqrt(change / gap) before (two-sided
        # quotients err by the product of the two vectors' errors) and are now below
        # (1e-8)^1.5 = 1e-12; at change <= 1e-12 |shift| + floor they are at round-off anyway. Nor
        # can any step bring a share below round-off: a backward-stable solve leaves each vector off
        # by about eps ||A|| / gap_q (first-order perturbation; ``0.1 floor`` is eps ||A||_1), which
        # at N = 10,000 is 2.5e-6 for mode 3. So the target share is the larger of 1e-12 and that,
        # and the rule change <= gap_q target^(2/3).
        gaps = _gaps(values, first)[active - first]
        converged = ((change <= 1e-12 * np.abs(shifts) + floor)
                     | (change <= gaps * np.maximum(1e-12, 0.1 * floor / gaps) ** (2.0 / 3.0)))
        active = active[~converged]
    _check_refined(band, values[first:], right[:, first:], products[:, first:])
    return values, right, left


def _gaps(values: np.ndarray, first: int) -> np.ndarray:
    """Distance from each eigenvalue values[first:] to the nearest other one (the rigid pair at 0
    counts for the first elastic mode), (rad/s)^2."""
    elastic = values[first:]
    below = np.empty_like(elastic)
    below[0], below[1:] = (0.0 if first else -np.inf), elastic[:-1]
    above = np.empty_like(elastic)
    above[-1], above[:-1] = np.inf, elastic[1:]
    return np.minimum(elastic - below, above - elastic)


def _check_refined(band, values, right, products) -> None:
    """Refined eigenpairs must be eigenpairs, and distinct (no two Ritz values on one mode);
    ``products`` is A right (band times each column, as the refinement computed it)."""
    residual = np.abs(products - right * values[None, :]).max(axis=0)
    if np.any(residual > 1e-8 * np.abs(values) + _round_off(band)):
        raise _NotConverged(f"residual {residual.max():.3g}")
    gaps = np.diff(values)
    if np.any(gaps <= 1e-9 * np.abs(values[1:])):
        raise _NotConverged("a mode was found twice")


def _embed(vectors: np.ndarray, free: np.ndarray | None) -> np.ndarray:
    """Vectors on the free unknowns as vectors on all of them, zero on the held ones (``free`` None:
    all are free, and the vectors are returned as they are)."""
    if free is None:
        return vectors
    full = np.zeros((free.size, vectors.shape[1]))
    full[free] = vectors
    return full


def _exact_rigid_modes(values, right, left, mass: np.ndarray, scaled: _Scaled):
    """Check the two lowest eigenvalues vanish, then put the exact rigid modes in their place.

    ``mass`` is M's diagonal; ``scaled.largest`` is max |K_ii / M_ii|, (rad/s)^2: the scale of the
    eigenvalues' round-off; ``scaled.rigid / root_mass`` are the rigid modes, mass-normalised (as
    :meth:`SlicedBat.rigid_modes`). ``left is right`` (the symmetric scheme) is kept on return."""
    largest = scaled.largest
    elastic = abs(values[2]) if values.size > 2 else largest
    tolerance = _RIGID_TOLERANCE * elastic + 1e3 * np.finfo(float).eps * largest
    if values.size >= 2 and np.any(np.abs(values[:2]) > tolerance):
        raise RuntimeError(f"a free bat must have two zero eigenvalues; got {values[:2]}")
    k = min(2, values.size)
    rigid = scaled.rigid[:, :k] / scaled.root_mass[:, None]
    values = values.copy()
    values[:k] = 0.0
    # the rigid modes are their own left vectors: remove their (round-off) share from the elastic ones
    weighted = (rigid * mass[:, None]).T
    symmetric = left is right
    right = np.concatenate([rigid, right[:, k:] - rigid @ (weighted @ right[:, k:])], axis=1)
    if symmetric:
        return values, right, right
    left = np.concatenate([rigid, left[:, k:] - rigid @ (weighted @ left[:, k:])], axis=1)
    return values, right, left


def _normalise(right: np.ndarray, left: np.ndarray | None, mass: np.ndarray):
    """Mass-normalise the right vectors, fix their sign, and scale left ones to W^T M Psi = 1
    (``left`` None: the symmetric scheme, whose left vectors are the right ones, returned as such)."""
    right = right / np.sqrt(np.einsum("ij,i,ij->j", right, mass, right))[None, :]
    displacement = right[0::2]
    size = np.abs(displacement)
    significant = size > 1e-6 * size.max(axis=0)
    last = displacement.shape[0] - 1 - np.argmax(significant[::-1], axis=0)
    sign = np.sign(displacement[last, np.arange(right.shape[1])])
    sign[sign == 0] = 1.0
    right *= sign[None, :]
    if left is None:
        return right, right
    left = left / np.einsum("ij,i,ij->j", left, mass, right)[None, :]
    return right, left


_ro = check.readonly  # batlab's one read-only-array helper (see batlab._validate)
