"""Bat geometry: the radius profile R(z) and the mass properties it implies.

A bat is a solid (or hollow) body of revolution about the z axis, z running from the knob (z = 0) to
the barrel end (z = L). Between the tabulated points the radius is interpolated by a monotone cubic
(PCHIP), which never overshoots, so a positive profile stays positive. Every integral over the profile
is done by 7-point Gauss-Legendre quadrature on each interval between tabulated points: exact for the
interpolant (R^4 of a cubic is of degree 12 <= 13), so mass properties do not depend on any slicing.

=========  =======================  ========  ===========
symbol     name                     unit      paper
=========  =======================  ========  ===========
z          ``z``                    m         Sec. II
R          ``outer_radius``         m         Eq. (6)
A          ``area(z)``              m^2       Eq. (1a)
A R^2/4    ``area_moment(z)``       m^4       Eq. (6)
rho        ``density``              kg/m^3    Eq. (9)
Y          ``youngs_modulus``       Pa        Eq. (4)
S          ``shear_modulus``        Pa        Eq. (1a)
M          ``mass``                 kg        Eq. (21)
I          ``moment_of_inertia()``  kg m^2    Eq. (22)
m_k, z_k   ``point_masses``         kg, m     -
=========  =======================  ========  ===========

A bat as it is measured: :meth:`Bat.from_diameters` takes a table of diameters (in inches, cm, mm or
m) and a named wood (:data:`batlab.woods.WOODS`); :meth:`Bat.with_point_mass` adds a point mass (an end
load, a weight ring), which every mass property includes and :func:`batlab.slice_bat` lumps onto the
slices.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import types
from collections.abc import Callable, Mapping

import numpy as np
from scipy.interpolate import PPoly

from . import _validate as check
from .units import inches_to_m
from .woods import Wood, _as_wood

__all__ = ["Bat", "PointMass", "LENGTH_UNITS", "WoodBatShape", "SHAPE_BOUNDS", "FIT_UPPER_BOUNDS",
           "integrate_over_intervals"]

_GAUSS_NODES, _GAUSS_WEIGHTS = map(check.frozen, np.polynomial.legendre.leggauss(7))

#: The units :meth:`Bat.from_diameters` takes, and their size in m.
LENGTH_UNITS: Mapping[str, float] = types.MappingProxyType(
    {"in": 0.0254, "cm": 0.01, "mm": 0.001, "m": 1.0})
#: A bat from :meth:`Bat.from_diameters` shorter than this (m) or thinner than this fraction of its
#: length was given in the wrong unit (the shortest bats, tee-ball bats, are 24 in = 0.61 m long;
#: the slimmest barrel, a fungo's 2 in on 37 in, is 5 % of the length).
_SHORTEST_BAT = 0.25  # m
_THINNEST_DIAMETER = 0.02  # of the length


@dataclasses.dataclass(frozen=True, kw_only=True)
class PointMass:
    """A point mass fixed to the bat: an end load, a weight ring, a knob weight.

    Parameters
    ----------
    at : float
        Its position on the axis, m from the knob (on the bat: 0 <= at <= L, checked by the Bat).
    mass : float
        kg, positive and finite.

    Examples
    --------
    >>> import batlab as bl
    >>> print(bl.PointMass(at=0.864, mass=0.050))
    PointMass(at=0.864, mass=0.05)
    """

    at: float
    mass: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "at", check.finite_float("at", self.at, "m"))
        object.__setattr__(self, "mass", check.positive_float("mass", self.mass, "kg"))


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class Bat:
    """A bat: radius profile along its axis and the elastic constants of its material.

    Build one with :meth:`Bat.from_diameters` (a measured table of diameters and a named wood),
    :meth:`Bat.from_profile` or :meth:`Bat.uniform` (or load a shipped bat, e.g.
    :func:`batlab.van_zandt_bat`); add end loads with :meth:`Bat.with_point_mass`. Vary a property
    with :func:`dataclasses.replace`; the arrays are read-only copies, so a shared reference bat
    cannot be changed by accident.

    Parameters
    ----------
    profile_z : ndarray, shape (n,)
        Strictly increasing positions along the axis, m, from 0 (knob) to the length L (barrel end).
    outer_radius : ndarray, shape (n,)
        Outer radius at ``profile_z``, m, positive.
    inner_radius : ndarray, shape (n,)
        Radius of the hollow core at ``profile_z``, m (zeros for a solid bat), below ``outer_radius``.
    density : float
        Mass density rho of the material, kg/m^3.
    youngs_modulus : float
        Young's modulus Y, Pa.
    shear_modulus : float
        Shear modulus S, Pa.
    shear_coefficient : float, default 1.0
        Timoshenko shear coefficient kappa multiplying S A in the shear force (the paper uses 1; for
        a solid circle Cowper's value is 6(1 + nu)/(7 + 6 nu), about 0.886 at nu = 0.3).
    name : str
        A label for plots and tables.
    point_masses : tuple of PointMass, default ()
        Point masses fixed to the bat (each on it, 0 <= at <= L); :attr:`mass`,
        :attr:`center_of_mass`, :meth:`moment_of_inertia` and the slices include them. Add one with
        :meth:`with_point_mass`.

    Warns
    -----
    UnitWarning
        For a length above 10 m (a bat is at most 42 in = 1.07 m: inches?) or, for a tapered
        profile, a largest radius above 6 % of the length (diameters given where the radii go?).
        The density and moduli are checked where they change an answer (:func:`batlab.slice_bat`,
        the recoil), so a unit density for mass properties stays silent. Silence them for a
        deliberate test bed with ``warnings.simplefilter("ignore", batlab.UnitWarning)``.
    """

    profile_z: np.ndarray = check.frozen_field()
    outer_radius: np.ndarray = check.frozen_field()
    inner_radius: np.ndarray = check.frozen_field()
    density: float
    youngs_modulus: float
    shear_modulus: float
    shear_coefficient: float = 1.0
    name: str = "bat"
    point_masses: tuple[PointMass, ...] = ()

    def __post_init__(self) -> None:
        z = check.finite_array("z", self.profile_z, "m")
        outer = check.finite_array("radius", self.outer_radius, "m")
        inner = check.finite_array("inner_radius", self.inner_radius, "m")
        _check_profile(z, outer, inner)
        for field, value in (("profile_z", z), ("outer_radius", outer), ("inner_radius", inner)):
            object.__setattr__(self, field, value)  # stored frozen (check.frozen_field)
        for field, unit in (("density", "kg/m^3"), ("youngs_modulus", "Pa"), ("shear_modulus", "Pa")):
            object.__setattr__(self, field, _material(field, getattr(self, field), unit))
        kappa = check.in_range("shear_coefficient", self.shear_coefficient, 0.0, 1.0,
                               low_open=True)
        object.__setattr__(self, "shear_coefficient", kappa)
        if not isinstance(self.name, str):
            raise TypeError(f"`name` must be a str; got {type(self.name).__name__} {self.name!r}")
        check.bat_geometry(float(z[-1]), float(outer.max()), uniform=bool(np.ptp(outer) == 0.0))
        self._set_interpolants(z, _pchip_coefficients(z, outer),
                               _pchip_coefficients(z, inner) if inner.any() else None)
        object.__setattr__(self, "point_masses", _checked_point_masses(self.point_masses, self._length))

    def _set_interpolants(self, z: np.ndarray, outer: np.ndarray, inner: np.ndarray | None) -> None:
        """Store the length and the PCHIP interpolants of the radii, from their PPoly coefficients
        (``inner`` None: a solid bat, whose core is the zero constant, as scipy's PCHIP through
        zeros)."""
        object.__setattr__(self, "_length", float(z[-1]))  # read often: no array view each time
        object.__setattr__(self, "_outer", _Pchip.of(z, outer))
        object.__setattr__(self, "_inner", _Pchip.of(z, inner) if inner is not None
                           else _Pchip.of(z, _zero_coefficients(z.size - 1), is_zero=True))

    # ----------------------------------------------------------------------------------------------
    @classmethod
    def from_profile(cls, z, radius, *, density: float, youngs_modulus: float,
                     shear_modulus: float, inner_radius=None, shear_coefficient: float = 1.0,
                     name: str = "bat") -> Bat:
        """Build a bat from a tabulated radius profile.

        Parameters
        ----------
        z : array_like, shape (n,)
            Strictly increasing positions from the knob, m; ``z[0]`` must be 0 and ``z[-1]`` is the
            length L.
        radius : array_like, shape (n,)
            Outer radius at ``z``, m, positive.
        density, youngs_modulus, shear_modulus : float
            rho in kg/m^3, Y and S in Pa; all positive.
        inner_radius : array_like, shape (n,), optional
            Radius of a hollow core, m, ``0 <= inner_radius < radius``; None for a solid bat.
        shear_coefficient : float, default 1.0
            Timoshenko kappa, in (0, 1].
        name : str, default "bat"

        Returns
        -------
        Bat

        Raises
        ------
        ValueError
            If z is not strictly increasing from 0, a radius is negative, zero or NaN, the inner
            radius is not below the outer one, or a modulus or the density is not positive.

        Examples
        --------
        >>> import batlab as bl
        >>> bat = bl.Bat.from_profile([0.0, 0.5, 1.0], [0.01, 0.02, 0.02], density=700.0,
        ...                           youngs_modulus=1.2e10, shear_modulus=8.8e8)
        >>> print(f"{bat.length:.3f} m, {bat.mass:.4f} kg")
        1.000 m, 0.7406 kg
        """
        z = check.finite_array("z", z, "m")
        radius = check.finite_array("radius", radius, "m")
        inner = np.zeros_like(radius) if inner_radius is None else inner_radius
        return cls(profile_z=z, outer_radius=radius, inner_radius=inner, density=density,
                   youngs_modulus=youngs_modulus, shear_modulus=shear_modulus,
                   shear_coefficient=shear_coefficient, name=name)

    @classmethod
    def _of_checked_solid_profile(cls, z: np.ndarray, radius: np.ndarray, coefficients: np.ndarray, *,
                                  density: float, youngs_modulus: float, shear_modulus: float,
                                  shear_coefficient: float, name: str) -> Bat:
        """:meth:`from_profile` of a solid bat without its checks, for batlab's own hot paths (an
        optimiser's next shape) whose profile and material are valid by construction: ``z``
        strictly increasing from 0, ``radius`` positive and finite, ``coefficients`` their PCHIP
        (:func:`_pchip_coefficients`, computed once by the caller), the material positive floats
        inside :data:`MATERIAL_RANGE`, kappa in (0, 1]. The same Bat as :meth:`from_profile`'s."""
        profile_z, outer, inner = check.frozen_together(z, radius, np.zeros_like(radius))
        bat = check.new_frozen(cls, profile_z=profile_z, outer_radius=outer, inner_radius=inner,
                               density=float(density), youngs_modulus=float(youngs_modulus),
                               shear_modulus=float(shear_modulus),
                               shear_coefficient=float(shear_coefficient), name=name, point_masses=())
        bat._set_interpolants(profile_z, check.frozen(coefficients), None)
        return bat

    @classmethod
    def uniform(cls, *, length: float, radius: float, density: float, youngs_modulus: float,
                shear_modulus: float, shear_coefficient: float = 1.0,
                name: str = "uniform rod") -> Bat:
        """A uniform solid cylinder: the test bed for exact beam theory.

        Parameters
        ----------
        length, radius : float
            L and R in m, positive.
        density, youngs_modulus, shear_modulus, shear_coefficient : float
            As for :meth:`from_profile`.

        Examples
        --------
        >>> import batlab as bl
        >>> rod = bl.Bat.uniform(length=1.0, radius=0.02, density=700.0,
        ...                      youngs_modulus=1.2e10, shear_modulus=8.8e8)
        >>> print(f"{rod.mass:.5f} kg, I_cm = {rod.moment_of_inertia():.6f} kg m^2")
        0.87965 kg, I_cm = 0.073392 kg m^2
        """
        length = check.positive_float("length", length, "m")
        radius = check.positive_float("radius", radius, "m")
        return cls.from_profile([0.0, length], [radius, radius], density=density,
                                youngs_modulus=youngs_modulus, shear_modulus=shear_modulus,
                                shear_coefficient=shear_coefficient, name=name)

    @classmethod
    def from_diameters(cls, z, diameters, *, unit: str = "in", wood: str | Wood = "ash",
                       inner_diameters=None, name: str | None = None,
                       youngs_modulus: float | None = None, shear_modulus: float | None = None,
                       density: float | None = None) -> Bat:
        """Build a bat as it is measured: diameters at stations along it, in one unit, and a wood.

        Parameters
        ----------
        z : array_like, shape (n,)
            Stations from the knob in ``unit``, strictly increasing from 0; ``z[-1]`` is the length.
        diameters : array_like, shape (n,)
            Outer diameters at ``z`` in ``unit``, positive (calipered across the bat).
        unit : {"in", "cm", "mm", "m"}, default "in"
            The unit of ``z``, ``diameters`` and ``inner_diameters`` (:data:`LENGTH_UNITS`),
            converted to m here.
        wood : str or Wood, default "ash"
            A key of :data:`batlab.woods.WOODS` (``"ash"``, ``"maple"``, ``"birch"``) or a
            :class:`batlab.woods.Wood`: the density and moduli not given below.
        inner_diameters : array_like, shape (n,), optional
            Diameters of a hollow core in ``unit``, ``0 <= inner < outer``; None for a solid bat.
        name : str, optional
            Default ``"<wood> bat"``, e.g. ``"white ash bat"``.
        youngs_modulus : float, optional
            Y in Pa, overriding the wood's (a measured or dynamic modulus).
        shear_modulus : float, optional
            S in Pa, overriding the wood's. When only ``youngs_modulus`` is given, S keeps the wood's
            ratio: S = ``wood.shear_ratio`` x Y.
        density : float, optional
            rho in kg/m^3, overriding the wood's (e.g. from the bat's weighed mass).

        Returns
        -------
        Bat

        Raises
        ------
        ValueError
            For an unknown unit or wood, ``z`` not strictly increasing from 0, a diameter that is not
            positive and finite, tables of different lengths, an inner diameter not below the outer
            one, or a modulus or density that is not positive.

        Warns
        -----
        UnitWarning
            For a bat shorter than 0.25 m or slimmer than 2 % of its length (a table in metres, or
            diameters in mm against stations in inches, passed with the wrong ``unit``) and, from
            :class:`Bat`, one longer than 10 m (inches passed as ``unit="m"``).

        Examples
        --------
        A 34-inch ash bat calipered every few inches:

        >>> import batlab as bl
        >>> z = [0, 1, 3, 10, 18, 22, 26, 30, 33, 34]                       # in from the knob
        >>> d = [2.3, 1.0, 0.95, 1.0, 1.4, 2.0, 2.45, 2.55, 2.55, 2.2]      # in across
        >>> bat = bl.Bat.from_diameters(z, d, unit="in", wood="ash")
        >>> print(f"{bat.name}: {bat.length:.4f} m, {bat.mass:.3f} kg, "
        ...       f"S/Y = {bat.shear_modulus / bat.youngs_modulus:.3f}")
        white ash bat: 0.8636 m, 0.901 kg, S/Y = 0.093
        """
        scale = _unit_scale(unit)
        material = _as_wood(wood)
        z, outer, inner = _checked_diameters(z, diameters, inner_diameters, unit)
        density = material.density if density is None else density
        if youngs_modulus is None:
            youngs_modulus = material.youngs_modulus
            shear_modulus = material.shear_modulus if shear_modulus is None else shear_modulus
        elif shear_modulus is None:
            shear_modulus = material.shear_ratio * check.positive_float("youngs_modulus",
                                                                        youngs_modulus, "Pa")
        _warn_about_table_unit(z[-1] * scale, float(outer.max()) * scale, z[-1], unit)
        return cls.from_profile(z * scale, 0.5 * scale * outer, inner_radius=0.5 * scale * inner,
                                density=density, youngs_modulus=youngs_modulus,
                                shear_modulus=shear_modulus,
                                name=f"{material.name} bat" if name is None else name)

    # ----------------------------------------------------------------------------------------------
    @property
    def length(self) -> float:
        """Length L of the bat, m."""
        return self._length

    @property
    def is_hollow(self) -> bool:
        """True when the bat has a hollow core somewhere."""
        return bool(np.any(self.inner_radius > 0.0))

    def radius(self, z) -> np.ndarray:
        """Outer radius R(z), m, at positions ``z`` in m (0 <= z <= L)."""
        return self._outer(self._on_bat(z))

    def hollow_radius(self, z) -> np.ndarray:
        """Inner (hollow core) radius at ``z``, m; zero for a solid bat."""
        return self._inner(self._on_bat(z))

    def area(self, z) -> np.ndarray:
        """Cross-section area pi (R_o^2 - R_i^2) at ``z``, m^2 (A in Eq. 1a)."""
        outer, inner = self.radius(z), self.hollow_radius(z)
        return np.pi * (outer**2 - inner**2)

    def area_moment(self, z) -> np.ndarray:
        """Second moment of area pi (R_o^4 - R_i^4)/4 about a diameter at ``z``, m^4 (A R^2/4, Eq. 6)."""
        outer, inner = self.radius(z), self.hollow_radius(z)
        return np.pi * (outer**4 - inner**4) / 4.0

    @property
    def mass(self) -> float:
        """Mass M = int rho A dz + sum_k m_k (the point masses), kg."""
        return self._profile_mass() + self._point_mass_total()

    def _profile_mass(self) -> float:
        """int rho A dz, kg: computed once (the recoil checks it on every call) and kept, since the
        fields it depends on are frozen."""
        mass = self.__dict__.get("_cached_profile_mass")
        if mass is None:
            mass = float(self.density * self._integrate(self.area))
            object.__setattr__(self, "_cached_profile_mass", mass)
        return mass

    @property
    def center_of_mass(self) -> float:
        """Position of the centre of mass from the knob, m (point masses included)."""
        first_moment = self.density * self._integrate(lambda z: self.area(z) * z)
        first_moment += sum(point.mass * point.at for point in self.point_masses)
        return float(first_moment / self.mass)

    def moment_of_inertia(self, pivot: float | None = None) -> float:
        """Moment of inertia about a transverse axis, kg m^2.

        Includes each thin disc's own rotary inertia rho (A R^2/4) dz about its diameter, as the paper's
        slices do (Eq. 9b), and each point mass's m_k (z_k - pivot)^2.

        Parameters
        ----------
        pivot : float, optional
            Position of the axis from the knob, m (0 <= pivot <= L); None for the centre of mass.

        Examples
        --------
        >>> import batlab as bl
        >>> rod = bl.Bat.uniform(length=1.0, radius=0.01, density=1000.0,
        ...                      youngs_modulus=1e10, shear_modulus=1e9)
        >>> m = rod.mass
        >>> print(f"{rod.moment_of_inertia(0.0) / (m / 3 + m * 0.01**2 / 4):.12f}")
        1.000000000000
        """
        axis = (self.center_of_mass if pivot is None
                else float(self._on_bat(check.finite_float("pivot", pivot, "m"), "pivot")))
        integrand = lambda z: self.area(z) * (z - axis) ** 2 + self.area_moment(z)  # noqa: E731
        points = sum(point.mass * (point.at - axis) ** 2 for point in self.point_masses)
        return float(self.density * self._integrate(integrand)) + points

    def with_point_mass(self, at: float, mass: float, *, name: str | None = None) -> Bat:
        """This bat with a point mass ``mass`` fixed at ``at`` (an end load, a weight ring): a new Bat.

        Parameters
        ----------
        at : float
            Where, m from the knob, on the bat (0 <= at <= L).
        mass : float
            kg, positive and finite (50 g is 0.050).
        name : str, optional
            The new bat's name; default this one's with the mass added, e.g.
            ``"bat + 50 g at 0.864 m"`` (so that the modes of the two cannot be mistaken).

        Returns
        -------
        Bat
            With ``Bat.point_masses`` one longer; :attr:`mass`, :attr:`center_of_mass`,
            :meth:`moment_of_inertia`, :func:`batlab.slice_bat` and so the modes, the recoil and the
            sweet spots all include it. Compute the modes of the new bat (those of this one belong to
            this one: the recoil functions refuse them).

        Raises
        ------
        ValueError
            For ``at`` off the bat or a mass that is not positive and finite.

        Warns
        -----
        UnitWarning
            For a mass above the bat's own (grams given as kg?).

        Examples
        --------
        >>> import batlab as bl
        >>> bat = bl.van_zandt_bat()
        >>> loaded = bat.with_point_mass(bat.length, 0.050)
        >>> print(f"{loaded.mass:.3f} kg, centre of mass {loaded.center_of_mass:.4f} m "
        ...       f"(was {bat.center_of_mass:.4f} m)")
        0.971 kg, centre of mass 0.6096 m (was 0.5958 m)
        """
        point = PointMass(at=at, mass=mass)
        position = float(self._on_bat(point.at, "at"))
        own = self.mass
        if point.mass > own:
            check.warn_unit(f"point mass {point.mass:.4g} kg is above the bat's own mass {own:.4g} kg: "
                            f"grams given as kg? 50 g is mass=0.050 {check._SILENCE}")
        if name is None:
            name = f"{self.name} + {point.mass * 1e3:.4g} g at {position:.4g} m"
        return dataclasses.replace(self, point_masses=(*self.point_masses,
                                                       PointMass(at=position, mass=point.mass)),
                                   name=name)

    def _point_mass_total(self) -> float:
        return float(sum(point.mass for point in self.point_masses))

    # ----------------------------------------------------------------------------------------------
    def _integrate(self, integrand: Callable[[np.ndarray], np.ndarray]) -> float:
        return float(integrate_over_intervals(self, integrand, np.array([0.0, self.length]))[0])

    def _on_bat(self, z, name: str = "z") -> np.ndarray:
        try:
            z = np.asarray(z, dtype=float)
        except (TypeError, ValueError):
            raise TypeError(f"`{name}` must be a position or an array of positions (in m); "
                            f"got {z!r}") from None
        if np.any(~np.isfinite(z)):
            raise ValueError(f"`{name}` must be finite (in m); got {z[~np.isfinite(z)].flat[0]}")
        tolerance = 1e-12 * self.length
        if np.any(z < -tolerance) or np.any(z > self.length + tolerance):
            bad = z[(z < -tolerance) | (z > self.length + tolerance)].flat[0]
            raise ValueError(f"`{name}` must lie on the bat (0 <= {name} <= {self.length:.4g} m); "
                             f"got {bad:.6g} m")
        return np.clip(z, 0.0, self.length)

    def __repr__(self) -> str:
        kind = "hollow" if self.is_hollow else "solid"
        points = "".join(f", {point.mass:.4g} kg at {point.at:.4g} m" for point in self.point_masses)
        return (f"Bat(name={self.name!r}, {kind}, L={self.length:.4g} m, M={self.mass:.4g} kg, "
                f"Y={self.youngs_modulus:.3g} Pa, S={self.shear_modulus:.3g} Pa, "
                f"rho={self.density:.4g} kg/m^3, kappa={self.shear_coefficient:.4g}{points})")


@dataclasses.dataclass(frozen=True, kw_only=True)
class WoodBatShape:
    """A wood bat described by a few radii and positions (all in m, z from the knob).

    The profile: a knob of radius ``knob_radius`` flaring down (cosine) to ``handle_radius`` at
    ``knob_length``; a straight handle widening to ``taper_start_radius`` at ``taper_start``; a smooth
    (cubic, zero slope at both ends) taper to ``barrel_radius`` at ``taper_end``; a straight barrel; and
    a rounded (elliptic) end of length ``end_length`` closing to ``end_radius_fraction`` of the barrel.
    :data:`SHAPE_BOUNDS` gives the range of each parameter over wood bats.

    Parameters
    ----------
    length : float, default 0.864
        L, m (the paper's bat: 34 in).
    knob_radius : float, default 0.0165
        Radius of the knob, m.
    knob_length : float, default 0.025
        Where the knob has flared down to the handle, m from the knob end.
    handle_radius : float, default 0.0118
        Radius of the handle at ``knob_length``, m.
    taper_start_radius : float, default 0.0140
        Radius where the taper starts, m (the handle widens linearly up to it).
    taper_start, taper_end : float, default 0.30, 0.56
        Where the taper to the barrel starts and ends, m from the knob.
    barrel_radius : float, default 0.0330
        Radius of the barrel, m.
    end_length : float, default 0.012
        Length of the rounded end, m.
    end_radius_fraction : float, default 0.85
        Radius at the very end as a fraction of the barrel's, 0 < fraction <= 1.

    Raises
    ------
    ValueError
        For a radius or length that is not positive, or corners out of order (the shape needs
        knob_length < taper_start < taper_end < length - end_length).

    Examples
    --------
    >>> import batlab as bl
    >>> shape = bl.WoodBatShape()
    >>> z, radius = shape.profile()
    >>> print(f"{z[-1]:.3f} m, barrel diameter {2 * radius.max() / 0.0254:.2f} in")
    0.864 m, barrel diameter 2.60 in
    """

    length: float = 0.864
    knob_radius: float = 0.0165
    knob_length: float = 0.025
    handle_radius: float = 0.0118
    taper_start_radius: float = 0.0140
    taper_start: float = 0.30
    taper_end: float = 0.56
    barrel_radius: float = 0.0330
    end_length: float = 0.012
    end_radius_fraction: float = 0.85

    def __post_init__(self) -> None:
        for name in ("length", "knob_radius", "knob_length", "handle_radius", "taper_start_radius",
                     "barrel_radius", "end_length"):
            object.__setattr__(self, name, check.positive_float(name, getattr(self, name), "m"))
        for name in ("taper_start", "taper_end"):
            object.__setattr__(self, name, check.finite_float(name, getattr(self, name), "m"))
        object.__setattr__(self, "end_radius_fraction",
                           check.in_range("end_radius_fraction", self.end_radius_fraction, 0.0, 1.0,
                                          low_open=True))
        ends = (self.knob_length, self.taper_start, self.taper_end, self.length - self.end_length)
        if not all(a < b for a, b in zip(ends, ends[1:])):
            raise ValueError("the shape needs knob_length < taper_start < taper_end < length - end_length "
                             f"(in m); got {', '.join(f'{e:.4g}' for e in ends)}")

    def radius(self, z) -> np.ndarray:
        """Outer radius at ``z`` (m), m."""
        z = check.finite_array("z", z, "m", ndim=np.ndim(z))
        knob = _blend(z, 0.3 * self.knob_length, self.knob_length, self.knob_radius, self.handle_radius,
                      cosine=True)
        handle = np.interp(z, [self.knob_length, self.taper_start],
                           [self.handle_radius, self.taper_start_radius])
        taper = _blend(z, self.taper_start, self.taper_end, self.taper_start_radius, self.barrel_radius)
        end_start = self.length - self.end_length
        s = np.clip((z - end_start) / self.end_length, 0.0, 1.0)
        end = self.barrel_radius * np.sqrt(1.0 - (1.0 - self.end_radius_fraction**2) * s**2)
        return np.select([z < self.knob_length, z < self.taper_start, z < end_start], [knob, handle, taper],
                         end)

    def profile(self, spacing: float = 0.002) -> tuple[np.ndarray, np.ndarray]:
        """Tabulate the profile every ``spacing`` m (and at the shape's corners): ``(z, radius)`` in m."""
        spacing = check.positive_float("spacing", spacing, "m")
        count = max(int(math.ceil(self.length / spacing)), 2)
        check.memory("spacing", spacing, 64.0 * count,  # z, R and the Bat's interpolants: ~8 doubles
                     f"{count} points along {self.length:.4g} m; use spacing >= "
                     f"{64.0 * self.length / check.MEMORY_LIMIT:.3g} m (the default 0.002 m is exact "
                     "to well below a micron)")
        corners = [self.knob_length, self.taper_start, self.taper_end, self.length - self.end_length]
        z = np.union1d(np.linspace(0.0, self.length, count + 1), corners)
        return z, self.radius(z)

    def bat(self, *, density: float, youngs_modulus: float, shear_modulus: float,
            shear_coefficient: float = 1.0, name: str = "wood bat") -> Bat:
        """The :class:`~batlab.Bat` of this shape."""
        z, radius = self.profile()
        return Bat.from_profile(z, radius, density=density, youngs_modulus=youngs_modulus,
                                shear_modulus=shear_modulus, shear_coefficient=shear_coefficient,
                                name=name)


def _blend(z, start, end, low, high, cosine=False):
    """Smoothly go from ``low`` at ``start`` to ``high`` at ``end`` (zero slope at both ends)."""
    s = np.clip((z - start) / (end - start), 0.0, 1.0)
    step = 0.5 - 0.5 * np.cos(np.pi * s) if cosine else s * s * (3.0 - 2.0 * s)
    return low + (high - low) * step

#: The range of each :class:`WoodBatShape` parameter over wood bats, (low, high) in m (the end
#: radius fraction: a ratio). The one table of shape bounds: :func:`batlab.design.design_bat`
#: searches it by default, :func:`batlab.reconstruct.nearest_shape` stays inside it, and
#: :func:`batlab.fit_bat` fits its five profile parameters within it, lowered where
#: :data:`FIT_UPPER_BOUNDS` says. The barrel is at most the rules' 2.75 in (34.925 mm) across;
#: the length 30 in (0.76 m) to the rules' 42 in (1.0668 m).
SHAPE_BOUNDS: Mapping[str, tuple[float, float]] = types.MappingProxyType({
    "length": (0.76, inches_to_m(42.0)),
    "knob_radius": (0.0140, 0.0200),
    "knob_length": (0.010, 0.050),
    "handle_radius": (0.0095, 0.0160),
    "taper_start_radius": (0.0105, 0.0200),
    "taper_start": (0.15, 0.45),
    "taper_end": (0.40, 0.75),
    "barrel_radius": (0.0270, inches_to_m(2.75) / 2),
    "end_length": (0.005, 0.025),
    "end_radius_fraction": (0.50, 1.00),
})
#: Where :func:`batlab.fit_bat` keeps a profile parameter below its :data:`SHAPE_BOUNDS` high, m:
#: the reconstruction of the paper's bat (a 1990s ash bat: thin handle, the taper ending by 0.72 m)
#: was made within these, and its shipped profile is the fit's answer within them.
FIT_UPPER_BOUNDS: Mapping[str, float] = types.MappingProxyType({
    "handle_radius": 0.0145, "taper_start_radius": 0.0190, "taper_end": 0.72, "barrel_radius": 0.0349,
})


def integrate_over_intervals(bat: Bat, integrand: Callable[[np.ndarray], np.ndarray],
                             edges: np.ndarray) -> np.ndarray:
    """Integrate ``integrand(z)`` over each interval ``[edges[k], edges[k+1]]`` of the bat.

    Each interval is split at the profile's tabulated points and integrated by 7-point Gauss-Legendre
    quadrature, which is exact for polynomials in the PCHIP profile up to degree 13.

    Parameters
    ----------
    bat : Bat
    integrand : callable
        Vectorised function of z in m.
    edges : ndarray, shape (k + 1,)
        Increasing interval ends, m, inside [0, L].

    Returns
    -------
    ndarray, shape (k,)
        The k integrals.
    """
    edges = _check_intervals(bat, integrand, edges)
    profile_z = bat.profile_z
    knots = profile_z[(profile_z > edges[0]) & (profile_z < edges[-1])]
    points = np.union1d(edges, knots)
    left, right = points[:-1], points[1:]
    half = 0.5 * (right - left)
    nodes = (0.5 * (left + right))[:, None] + half[:, None] * _GAUSS_NODES[None, :]
    values = integrand(nodes.ravel()).reshape(nodes.shape)
    pieces = (values * _GAUSS_WEIGHTS[None, :]).sum(axis=1) * half
    starts = np.searchsorted(points, edges[:-1])
    return np.add.reduceat(pieces, starts)


def _check_intervals(bat: Bat, integrand, edges) -> np.ndarray:
    """Checked arguments of :func:`integrate_over_intervals` (cheap: the stages call it often)."""
    check.instance("bat", bat, Bat)
    if not callable(integrand):
        raise TypeError(f"`integrand` must be a callable f(z); got {type(integrand).__name__}")
    if not (type(edges) is np.ndarray and edges.dtype == np.float64 and edges.ndim == 1):
        edges = check.finite_array("edges", edges, "m")
    tolerance = 1e-12 * bat.length
    if edges.size < 2 or not (edges[0] >= -tolerance and edges[-1] <= bat.length + tolerance
                              and bool(np.all(edges[1:] > edges[:-1]))):  # NaN fails every test
        raise ValueError(f"`edges` must be at least 2 increasing positions on the bat (0 <= edges <= "
                         f"{bat.length:.4g} m); got {np.array2string(edges, threshold=6)} m")
    return edges


class _Pchip(PPoly):
    """A Bat's monotone cubic (PCHIP) interpolant of a radius: scipy's ``PchipInterpolator(z, values)``
    as a PPoly on the knots z (m), built by :meth:`of` from :func:`_pchip_coefficients` (scipy's
    arithmetic without its input handling, which costs ten times the interpolant;
    ``tests/test_geometry.py`` checks they agree).

    ``coefficients`` is the PPoly's coefficient array, shape (4, n - 1), as a plain attribute (the
    ``c`` property converts on every access, and the slicing reads it often); ``is_zero`` marks the
    zero radius of a solid bat's core.
    """

    @classmethod
    def of(cls, z: np.ndarray, coefficients: np.ndarray, is_zero: bool = False) -> _Pchip:
        interpolant = cls.construct_fast(coefficients, z)
        interpolant.coefficients, interpolant.is_zero = coefficients, is_zero
        return interpolant


@functools.lru_cache(maxsize=8)
def _zero_coefficients(intervals: int) -> np.ndarray:
    """The PPoly coefficients of the zero radius on ``intervals`` intervals, frozen (shared)."""
    return check.frozen(np.zeros((4, intervals)))


def _pchip_coefficients(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """PPoly coefficients, shape (4, n - 1), of the PCHIP interpolant through (x, y): Fritsch-Carlson
    slopes (weighted harmonic means, zero at extrema and next to flat runs) and Moler's one-sided
    three-point end slopes, kept shape-preserving, as scipy's PchipInterpolator computes them."""
    h = x[1:] - x[:-1]
    slope = (y[1:] - y[:-1]) / h
    if y.size == 2:
        derivative = np.array([slope[0], slope[0]])
    else:
        sign = np.sign(slope)
        flat = (sign[1:] != sign[:-1]) | (slope[1:] == 0) | (slope[:-1] == 0)
        w1, w2 = 2 * h[1:] + h[:-1], h[1:] + 2 * h[:-1]
        derivative = np.empty_like(y)
        with np.errstate(divide="ignore", invalid="ignore"):
            mean = (w1 / slope[:-1] + w2 / slope[1:]) / (w1 + w2)
            derivative[1:-1] = np.where(flat, 0.0, 1.0 / mean)
        derivative[0] = _pchip_end(h[0], h[1], slope[0], slope[1])
        derivative[-1] = _pchip_end(h[-1], h[-2], slope[-1], slope[-2])
    t = (derivative[:-1] + derivative[1:] - 2 * slope) / h
    return np.stack([t / h, (slope - derivative[:-1]) / h - t, derivative[:-1], y[:-1]])


def _pchip_end(h0: float, h1: float, m0: float, m1: float) -> float:
    """PCHIP's end slope: the one-sided three-point estimate, zero if its sign differs from the end
    interval's slope, capped at three times that slope where the data turn."""
    d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
    if np.sign(d) != np.sign(m0):
        return 0.0
    if np.sign(m0) != np.sign(m1) and abs(d) > 3.0 * abs(m0):
        return 3.0 * m0
    return d


#: Sizes (m) and material constants (kg/m^3, Pa) a Bat accepts: far beyond any bat (or test rod), and
#: well inside what double precision handles in R^4 L, Y R^4 and the frequencies (beyond them mass
#: properties and stiffnesses underflow or overflow).
SIZE_RANGE = (1e-9, 1e6)  # m
MATERIAL_RANGE = (1e-30, 1e30)  # kg/m^3 and Pa


def _material(name: str, value: object, unit: str) -> float:
    """A density or modulus: positive, finite and inside MATERIAL_RANGE."""
    number = check.positive_float(name, value, unit)
    low, high = MATERIAL_RANGE
    if not low <= number <= high:
        raise ValueError(f"`{name}` must satisfy {low:.0e} <= {name} <= {high:.0e} (in {unit}, the range "
                         f"double precision handles); got {number:.6g} {unit}")
    return number


def _check_profile(z: np.ndarray, outer: np.ndarray, inner: np.ndarray) -> None:
    if z.size < 2:
        raise ValueError(f"`z` must hold at least 2 points; got {z.size}")
    if outer.shape != z.shape or inner.shape != z.shape:
        raise ValueError(f"`radius` and `inner_radius` must have the shape of `z` {z.shape}; "
                         f"got {outer.shape} and {inner.shape}")
    if z[0] != 0.0:
        raise ValueError(f"`z` must start at the knob, z[0] = 0 m; got z[0] = {z[0]:.6g} m")
    steps = np.diff(z)
    if np.any(steps <= 0.0):
        k = int(np.flatnonzero(steps <= 0.0)[0])
        raise ValueError(f"`z` must be strictly increasing (z[k+1] > z[k]); got z[{k}] = {z[k]:.6g} m "
                         f"and z[{k + 1}] = {z[k + 1]:.6g} m")
    if np.any(outer <= 0.0):
        k = int(np.flatnonzero(outer <= 0.0)[0])
        raise ValueError(f"`radius` must be positive (radius > 0 m); got {outer[k]:.6g} m at index {k}")
    low, high = SIZE_RANGE
    if not low <= z[-1] <= high:
        raise ValueError(f"the length `z[-1]` must satisfy {low:.0e} <= length <= {high:.0e} (in m); "
                         f"got {z[-1]:.6g} m")
    if outer.min() < low or outer.max() > high:
        k = int(np.flatnonzero((outer < low) | (outer > high))[0])
        raise ValueError(f"`radius` must satisfy {low:.0e} <= radius <= {high:.0e} (in m); got "
                         f"{outer[k]:.6g} m at index {k}")
    if np.any(inner < 0.0):
        k = int(np.flatnonzero(inner < 0.0)[0])
        raise ValueError(f"`inner_radius` must be >= 0 m; got {inner[k]:.6g} m at index {k}")
    if np.any(inner >= outer):
        k = int(np.flatnonzero(inner >= outer)[0])
        raise ValueError(f"`inner_radius` must be below the outer radius (0 <= inner_radius < radius); "
                         f"got inner {inner[k]:.6g} m >= outer {outer[k]:.6g} m at index {k}")


def _checked_point_masses(point_masses, length: float) -> tuple[PointMass, ...]:
    """The Bat's ``point_masses`` as a tuple of PointMass, each on the bat (0 <= at <= L)."""
    if isinstance(point_masses, PointMass) or not isinstance(point_masses, (tuple, list)):
        raise TypeError("`point_masses` must be a tuple of batlab.PointMass (add one with "
                        f"bat.with_point_mass(at, mass)); got {point_masses!r}")
    checked = []
    for point in point_masses:
        if not isinstance(point, PointMass):
            raise TypeError(f"`point_masses` must hold batlab.PointMass objects; got {point!r}")
        tolerance = 1e-12 * length
        if not -tolerance <= point.at <= length + tolerance:
            raise ValueError(f"a point mass must lie on the bat (0 <= at <= {length:.4g} m); got at = "
                             f"{point.at:.6g} m")
        checked.append(point if 0.0 <= point.at <= length
                       else PointMass(at=min(max(point.at, 0.0), length), mass=point.mass))
    return tuple(checked)


def _unit_scale(unit) -> float:
    """The size of ``unit`` in m, else ValueError listing :data:`LENGTH_UNITS`."""
    if not isinstance(unit, str) or unit not in LENGTH_UNITS:
        raise ValueError(f"`unit` must be one of {', '.join(map(repr, LENGTH_UNITS))}; got {unit!r}")
    return LENGTH_UNITS[unit]


def _checked_diameters(z, diameters, inner_diameters, unit: str):
    """The tables of :meth:`Bat.from_diameters`, checked in the caller's ``unit``."""
    z = check.finite_array("z", z, unit)
    outer = check.finite_array("diameters", diameters, unit)
    inner = (np.zeros_like(outer) if inner_diameters is None
             else check.finite_array("inner_diameters", inner_diameters, unit))
    if outer.shape != z.shape or inner.shape != z.shape:
        raise ValueError(f"`z`, `diameters` and `inner_diameters` must have one entry per station; got "
                         f"{z.size} stations, {outer.size} diameters"
                         + ("" if inner_diameters is None else f" and {inner.size} inner diameters"))
    if z.size < 2 or z[0] != 0.0:
        raise ValueError(f"`z` must hold at least 2 stations from the knob, z[0] = 0 (in {unit}); got "
                         f"{np.array2string(z, threshold=6)} {unit}")
    steps = np.diff(z)
    if np.any(steps <= 0.0):
        k = int(np.flatnonzero(steps <= 0.0)[0])
        raise ValueError(f"`z` must be strictly increasing (z[k+1] > z[k], in {unit}); got z[{k}] = "
                         f"{z[k]:.6g} {unit} and z[{k + 1}] = {z[k + 1]:.6g} {unit}")
    for label, values, low in (("diameters", outer, "0 <"), ("inner_diameters", inner, "0 <=")):
        bad = values <= 0.0 if low == "0 <" else values < 0.0
        if np.any(bad):
            k = int(np.flatnonzero(bad)[0])
            raise ValueError(f"`{label}` must satisfy {low} {label} (in {unit}); got {values[k]:.6g} "
                             f"{unit} at station {k} (z = {z[k]:.6g} {unit})")
    if np.any(inner >= outer):
        k = int(np.flatnonzero(inner >= outer)[0])
        raise ValueError(f"`inner_diameters` must be below `diameters` (0 <= inner < outer, in {unit}); "
                         f"got {inner[k]:.6g} {unit} >= {outer[k]:.6g} {unit} at station {k}")
    return z, outer, inner


def _warn_about_table_unit(length: float, largest_diameter: float, table_length: float,
                           unit: str) -> None:
    """Warn when a diameters table read in ``unit`` makes a bat no bat is (the wrong unit?)."""
    if length < _SHORTEST_BAT:
        check.warn_unit(f"bat length {length:.4g} m (z[-1] = {table_length:.6g} {unit}) is below any "
                        f"bat's (tee-ball bats are 24 in = 0.61 m long): is the table in another unit "
                        f"than unit={unit!r}? (a table in metres needs unit='m') {check._SILENCE}")
    elif largest_diameter < _THINNEST_DIAMETER * length:
        check.warn_unit(f"largest diameter {largest_diameter:.4g} m is {largest_diameter / length:.2%} of "
                        f"the length {length:.4g} m; no bat's is below {_THINNEST_DIAMETER:.0%}: are "
                        f"`diameters` in another unit than `z` (both must be in unit={unit!r})? "
                        f"{check._SILENCE}")
