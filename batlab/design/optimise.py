"""Designing a bat: an optimiser over a few :class:`batlab.WoodBatShape` parameters (beyond the paper).

Under the rules (length and diameter) and a mass / moment-of-inertia :class:`Budget`, for one of two
objectives (``batlab.design.objectives``): the width of the region within 2 % of the peak exit
speed (maximised) or the distance between the node of mode 3 and the centre of percussion
(minimised). The search bounds come from :data:`batlab.geometry.SHAPE_BOUNDS`.
"""

from __future__ import annotations

import dataclasses
import math
import types
from collections.abc import Mapping, Sequence

import numpy as np
from scipy.optimize import differential_evolution, minimize

from .. import _validate as check
from .._progress import progress
from ..beam import slice_bat
from ..geometry import SHAPE_BOUNDS, Bat, WoodBatShape, _pchip_coefficients
from ..impact import elastic_admittance
from ..modes import NormalModes, _modes_near, modes_of, normal_modes
from ..options import ModelOptions, accepts_old_keywords, resolve
from ..reconstruct import _mass_properties
from ..recoil import SWINGS, Swing, _impact_limits, _q_factor, barrel_node, center_of_percussion, recoil_speed
from ..units import inches_to_m
from .objectives import SWING_PIVOT, _GRID_POINTS, _swing_about, sweet_spot_width, swing_about, width_within

__all__ = ["MAX_LENGTH", "MAX_DIAMETER", "OBJECTIVES", "METHODS", "DESIGN_PARAMETERS",
           "DEFAULT_BOUNDS", "Budget", "DesignEvaluation", "BatDesign", "evaluate_design",
           "design_bat"]

#: The rules used here (the paper's era): length at most 42 in, diameter at most 2.75 in, in m.
#: (Major League rules have allowed only 2.61 in since about 2010: pass ``max_diameter`` for that.)
MAX_LENGTH = inches_to_m(42.0)
MAX_DIAMETER = inches_to_m(2.75)
#: The objectives of :func:`design_bat`: ``"width"`` (maximise the width within ``fraction`` of the
#: peak exit speed) and ``"node-cop"`` (minimise abs(node of mode 3 - centre of percussion)).
OBJECTIVES = ("width", "node-cop")
#: Optimisers: scipy's bounded Nelder-Mead and Powell from the start design, or differential evolution.
METHODS = ("nelder-mead", "powell", "differential-evolution")
#: The WoodBatShape fields :func:`design_bat` may vary.
DESIGN_PARAMETERS = ("length", "knob_radius", "handle_radius", "taper_start_radius", "taper_start",
                     "taper_end", "barrel_radius", "end_length")
#: Default search bounds of the free parameters, m: :data:`batlab.geometry.SHAPE_BOUNDS` (the one
#: table of shape bounds; the barrel at most the rules' 2.75 in diameter).
DEFAULT_BOUNDS: Mapping[str, tuple[float, float]] = types.MappingProxyType(
    {name: SHAPE_BOUNDS[name] for name in ("handle_radius", "taper_start_radius", "taper_start",
                                           "taper_end", "barrel_radius", "knob_radius", "length",
                                           "end_length")})
_DEFAULT_FREE = ("handle_radius", "taper_start_radius", "taper_start", "taper_end", "barrel_radius")
_INFEASIBLE = 1.0  # score of an infeasible design: above every feasible score (those are < 1 m)
_SIMPLEX_STEP = 0.1  # initial Nelder-Mead simplex: 10 % of each parameter's range
_DE_POPULATION = 5  # differential evolution: population = 5 x (number of free parameters)
_WARM_DESIGNS = 9  # recent designs whose modes may start the next solve (a simplex in 8 parameters)


@dataclasses.dataclass(frozen=True, kw_only=True)
class Budget:
    """What a design must satisfy: the rules, a fixed mass and a band of moments of inertia.

    Parameters
    ----------
    mass : float
        M, kg: every design weighs exactly this; the wood's density follows from its volume.
    inertia_band : (float, float)
        Allowed moment of inertia (low <= high), kg m^2, about ``inertia_pivot``.
    inertia_pivot : float, optional
        Axis of the moment of inertia, m from the knob; None (default) for the centre of mass (the
        paper's I). 0.1524 m (6 in) is the usual "swing weight" axis.
    density_band : (float, float), default (550.0, 800.0)
        Densities a bat wood may have, kg/m^3 (ash about 600-700, maple 650-750). The moduli are held
        fixed within the band.
    max_length : float, default MAX_LENGTH (42 in)
        m, at most the rules' 42 in.
    max_diameter : float, default MAX_DIAMETER (2.75 in)
        m, at most the rules' 2.75 in.
    monotone : bool, default True
        Require a bat-like profile that never narrows from the handle to the barrel
        (``handle_radius <= taper_start_radius <= barrel_radius``).

    Raises
    ------
    ValueError
        For a non-positive mass, a band with low > high or non-positive ends, or limits beyond the
        rules.

    Examples
    --------
    >>> import batlab.design as design
    >>> budget = design.Budget(mass=0.921, inertia_band=(0.042, 0.0446))
    >>> print(f"{budget.max_length:.4f} m, {budget.max_diameter:.5f} m")
    1.0668 m, 0.06985 m
    """

    mass: float
    inertia_band: tuple[float, float]
    inertia_pivot: float | None = None
    density_band: tuple[float, float] = (550.0, 800.0)
    max_length: float = MAX_LENGTH
    max_diameter: float = MAX_DIAMETER
    monotone: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "mass", check.positive_float("mass", self.mass, "kg"))
        object.__setattr__(self, "inertia_band", _band("inertia_band", self.inertia_band, "kg m^2"))
        object.__setattr__(self, "density_band", _band("density_band", self.density_band, "kg/m^3"))
        if self.inertia_pivot is not None:
            object.__setattr__(self, "inertia_pivot",
                               check.in_range("inertia_pivot", self.inertia_pivot, 0.0, MAX_LENGTH, "m"))
        object.__setattr__(self, "max_length", check.in_range("max_length", self.max_length, 0.0,
                                                              MAX_LENGTH, "m", low_open=True))
        object.__setattr__(self, "max_diameter", check.in_range("max_diameter", self.max_diameter, 0.0,
                                                                MAX_DIAMETER, "m", low_open=True))
        check.flag("monotone", self.monotone)

    def moment_of_inertia(self, bat: Bat) -> float:
        """The budget's I of ``bat`` (about ``inertia_pivot`` or the centre of mass), kg m^2."""
        return check.instance("bat", bat, Bat).moment_of_inertia(self.inertia_pivot)


def _band(name: str, band, unit: str) -> tuple[float, float]:
    try:
        low, high = (float(value) for value in band)
    except (TypeError, ValueError):
        raise ValueError(f"`{name}` must be a pair (low, high) (in {unit}); got {band!r}") from None
    if not (math.isfinite(low) and math.isfinite(high) and 0.0 < low <= high):
        raise ValueError(f"`{name}` must satisfy 0 < low <= high (in {unit}); got ({low:.6g}, {high:.6g})")
    return (low, high)


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class DesignEvaluation:
    """One design, evaluated: feasibility and the objective's value.

    Attributes
    ----------
    shape : batlab.WoodBatShape or None
        None if the parameters do not make a valid shape.
    bat : batlab.Bat or None
        The bat (density set by the budget's mass), None for an invalid shape.
    feasible : bool
    violations : tuple of str
        What the design breaks, in words (empty when feasible).
    value : float
        The objective's physical value, m: the width for "width", abs(node - cop) for "node-cop"
        (NaN when infeasible).
    score : float
        What the optimiser minimises: -width or abs(node - cop) (< 1 m), or 1 + the total relative
        violation for an infeasible design.
    modes : batlab.NormalModes or None
        The modes the objective was computed from (``options.n_modes`` of them for "width", 3 for
        "node-cop"); None when the objective was not computed (an infeasible design).
    """

    shape: WoodBatShape | None
    bat: Bat | None
    feasible: bool
    violations: tuple[str, ...]
    value: float
    score: float
    modes: NormalModes | None = dataclasses.field(default=None, repr=False)  # its arrays: too long


@dataclasses.dataclass(frozen=True, kw_only=True)
class _Settings:
    """Everything that turns a shape into a score (built once per :func:`design_bat` call)."""

    objective: str
    budget: Budget
    youngs_modulus: float
    shear_modulus: float
    swing: Swing
    swing_pivot: float
    fraction: float
    cop_pivot: float
    options: ModelOptions
    name: str


@accepts_old_keywords("n_slices", "n_modes", "scheme")
def evaluate_design(shape: WoodBatShape, objective: str = "width", *, budget: Budget,
                    youngs_modulus: float = 1.2e10, shear_modulus: float = 8.8e8,
                    swing: Swing = SWINGS["paper"], swing_pivot: float = SWING_PIVOT,
                    fraction: float = 0.02, cop_pivot: float = 0.10,
                    options: ModelOptions | None = None, name: str = "designed bat"
                    ) -> DesignEvaluation:
    """Check a shape against the budget and evaluate one objective (one step of :func:`design_bat`).

    Parameters
    ----------
    shape : WoodBatShape or Mapping[str, float]
        The design; or its parameters (WoodBatShape fields, the rest from WoodBatShape's defaults),
        which the optimiser may also propose out of order (an infeasible design, not an error).
    objective : {"width", "node-cop"}, default "width"
        See ``OBJECTIVES``.
    budget : Budget
    youngs_modulus, shear_modulus : float, default 1.2e10, 8.8e8
        Y and S of the wood, Pa (the paper's Table I).
    swing : Swing, default ``Swing.paper()``
        For "width": swung about ``swing_pivot`` (:func:`swing_about`).
    swing_pivot : float, default SWING_PIVOT (0.125 m)
    fraction : float, default 0.02
        For "width": the band below the peak exit speed.
    cop_pivot : float, default 0.10
        For "node-cop": the pivot of the centre of percussion, m.
    options : ModelOptions, optional
        The model: slices (at least 8), scheme, modes kept for the elastic exit speed (counting the
        rigid ones), damping, pulse and spread; default ``ModelOptions()``, the paper's.
    name : str
        The bat's name.

    Returns
    -------
    DesignEvaluation

    Examples
    --------
    >>> import batlab as bl, batlab.design as design
    >>> budget = design.Budget(mass=0.95, inertia_band=(0.035, 0.040))
    >>> result = design.evaluate_design(bl.WoodBatShape(), "node-cop", budget=budget)
    >>> print(result.feasible, f"{1e3 * result.value:.1f} mm, rho = {result.bat.density:.0f} kg/m^3")
    True 6.8 mm, rho = 564 kg/m^3
    >>> light = design.Budget(mass=0.921, inertia_band=(0.040, 0.045))
    >>> print(design.evaluate_design(bl.WoodBatShape(), "node-cop", budget=light).violations)
    ('density 546.644 kg/m^3 outside [550, 800]', 'moment of inertia 0.0355478 kg m^2 outside [0.04, 0.045]')
    """
    settings = _settings(objective, budget, youngs_modulus, shear_modulus, swing, swing_pivot, fraction,
                         cop_pivot, options, name)
    if isinstance(shape, WoodBatShape):
        return _evaluate(dataclasses.asdict(shape), settings)
    if not isinstance(shape, Mapping):
        raise TypeError(f"`shape` must be a batlab.WoodBatShape or a mapping of its fields; got "
                        f"{type(shape).__name__}")
    unknown = set(shape) - {field.name for field in dataclasses.fields(WoodBatShape)}
    if unknown:
        raise ValueError(f"`shape` may only give WoodBatShape fields; got {sorted(unknown)}")
    return _evaluate({**dataclasses.asdict(WoodBatShape()), **{k: float(v) for k, v in shape.items()}},
                     settings)


def _settings(objective, budget, youngs_modulus, shear_modulus, swing, swing_pivot, fraction, cop_pivot,
              options, name) -> _Settings:
    check.choice("objective", objective, OBJECTIVES)
    if not isinstance(budget, Budget):
        raise TypeError(f"`budget` must be a batlab.design.Budget; got {type(budget).__name__}")
    if not isinstance(swing, Swing):
        raise TypeError(f"`swing` must be a batlab.Swing; got {type(swing).__name__}")
    options = resolve(options)
    check.whole_number("n_slices", options.n_slices, 8)
    return _Settings(objective=objective, budget=budget,
                     youngs_modulus=check.positive_float("youngs_modulus", youngs_modulus, "Pa"),
                     shear_modulus=check.positive_float("shear_modulus", shear_modulus, "Pa"),
                     swing=swing, swing_pivot=check.positive_float("swing_pivot", swing_pivot, "m"),
                     fraction=check.in_range("fraction", fraction, 0.0, 1.0, low_open=True,
                                             high_open=True),
                     cop_pivot=check.in_range("cop_pivot", cop_pivot, 0.0, MAX_LENGTH, "m"),
                     options=options, name=name)


def _evaluate(parameters: dict, settings: _Settings, warm: _WarmStart | None = None) -> DesignEvaluation:
    """Build the bat of ``parameters`` (WoodBatShape fields), check the budget, score the objective.

    ``warm`` carries the modes of the recent evaluations of one optimisation, to start this one's
    eigen-solve from those of the nearest design when the bats are close (same modes to round-off,
    fewer steps)."""
    if warm is not None:
        warm.point = np.fromiter(parameters.values(), dtype=float, count=len(parameters))
    order = _ordering_violation(parameters)
    if order > 0.0:
        return _infeasible(None, None, ("knob_length < taper_start < taper_end < length - end_length "
                                        "is broken",), order)
    shape = WoodBatShape(**parameters)
    bat, properties, violations, amount = _checked_bat(shape, settings, build=warm is None)
    if amount > 0.0:  # inside an optimisation (warm) the bat of a rejected design is not built
        return _infeasible(shape, bat, violations, amount)
    try:
        value, modes = _objective_value(bat, properties, settings, warm)
    except ValueError as error:  # e.g. a centre of percussion beyond the barrel end
        return _infeasible(shape, bat, (str(error),), 1.0)
    score = -value if settings.objective == "width" else value
    return DesignEvaluation(shape=shape, bat=bat, feasible=True, violations=(), value=value, score=score,
                            modes=modes)


class _WarmStart:
    """The modes of the last few designs of one optimisation, to start the next design's eigen-solve
    from the nearest one's (see :func:`batlab.modes._modes_near`).

    Nelder-Mead tries each point near the centroid of its simplex, not near the point tried last;
    keeping the simplex's worth of designs (d + 1 for d free parameters, ``_WARM_DESIGNS`` at most)
    lets the solve start from the nearest vertex, in the parameters (m), which the refinement
    accepts more often and finishes in fewer steps. ``point`` is the parameter vector of the design
    being evaluated (set by :func:`_evaluate`).
    """

    def __init__(self) -> None:
        self.point: np.ndarray | None = None
        self._points: list[np.ndarray] = []
        self._modes: list[NormalModes] = []
        self._counts: list[int] = []

    def nearest(self, count: int) -> NormalModes | None:
        """The modes (``count`` of them) of the recent design nearest ``point``, or None."""
        if not self._points:
            return None
        distances = np.square(np.array(self._points) - self.point).sum(axis=1)
        distances[np.array(self._counts) != count] = np.inf
        best = int(np.argmin(distances))
        return self._modes[best] if np.isfinite(distances[best]) else None

    def remember(self, modes: NormalModes) -> None:
        for kept, item in ((self._points, self.point), (self._modes, modes),
                           (self._counts, int(modes.frequencies_hz.size))):
            kept.append(item)
            del kept[:-_WARM_DESIGNS]


def _infeasible(shape, bat, violations, amount) -> DesignEvaluation:
    return DesignEvaluation(shape=shape, bat=bat, feasible=False, violations=tuple(violations),
                            value=math.nan, score=_INFEASIBLE + float(amount))


def _ordering_violation(parameters: Mapping[str, float]) -> float:
    """Relative amount by which the shape's corners are out of order (0 if in order)."""
    ends = (parameters["knob_length"], parameters["taper_start"], parameters["taper_end"],
            parameters["length"] - parameters["end_length"])
    gaps = [max(0.0, a - b + 1e-9) for a, b in zip(ends, ends[1:])]
    return sum(gaps) / parameters["length"]


def _budget_check(shape: WoodBatShape, settings: _Settings) -> tuple[Bat, list[str], float]:
    """The bat of ``shape`` at the budget's mass, what it violates, and by how much (relative)."""
    bat, _, violations, amount = _checked_bat(shape, settings)
    return bat, violations, amount


def _checked_bat(shape: WoodBatShape, settings: _Settings, *, build: bool = True):
    """The bat of ``shape`` at the budget's mass, its (M, z_cm, I_cm) in kg, m and kg m^2, what it
    violates, and by how much (relative).

    The mass properties come from one quadrature of the profile's PCHIP interpolant (the bat's own,
    :func:`batlab.reconstruct._mass_properties`), which also fixes the density, so the bat is built
    once, and only if it keeps the budget or ``build`` is True (else the bat returned is None).
    """
    budget = settings.budget
    z, radius = shape.profile()
    coefficients = _pchip_coefficients(z, radius)
    volume, centre, inertia = _mass_properties(z, coefficients, 1.0)
    density = budget.mass / volume  # the mass fixes the density
    properties = (density * volume, centre, density * inertia)
    diameter = 2.0 * float(np.max(radius))
    budget_inertia = properties[2] if budget.inertia_pivot is None else (  # parallel axes
        properties[2] + properties[0] * (centre - budget.inertia_pivot) ** 2)
    checks = (("length", float(z[-1]), 0.0, budget.max_length, "m"),
              ("largest diameter", diameter, 0.0, budget.max_diameter, "m"),
              ("density", density, *budget.density_band, "kg/m^3"),
              ("moment of inertia", budget_inertia, *budget.inertia_band, "kg m^2"))
    if budget.monotone:
        checks += (("handle radius", shape.handle_radius, 0.0, shape.taper_start_radius, "m"),
                   ("taper start radius", shape.taper_start_radius, 0.0, shape.barrel_radius, "m"))
    violations, amount = [], 0.0
    for what, value, low, high, unit_name in checks:
        excess = max(low - value, value - high, 0.0) / high
        if excess > 0.0:
            violations.append(f"{what} {value:.6g} {unit_name} outside [{low:.6g}, {high:.6g}]")
            amount += excess
    # (the shape's profile is valid by construction, the density positive and the moduli checked
    # by _settings: the bat is built without Bat.from_profile's checks, from the PCHIP just made)
    bat = None if amount > 0.0 and not build else Bat._of_checked_solid_profile(
        z, radius, coefficients, density=density, youngs_modulus=settings.youngs_modulus,
        shear_modulus=settings.shear_modulus, shear_coefficient=1.0, name=settings.name)
    return bat, properties, violations, amount


def _objective_value(bat: Bat, properties, settings: _Settings,
                     warm: _WarmStart | None = None) -> tuple[float, NormalModes]:
    """abs(node - cop) or the sweet-spot width of ``bat``, m, as :func:`node_cop_distance` and
    :func:`sweet_spot_width` (with :func:`swing_about`) compute them, from the bat's mass properties
    (M, z_cm, I_cm) computed once: the elastic exit speed is Eq. (26) (:func:`batlab.recoil_speed`)
    with the admittance of the modes (:func:`batlab.impact.elastic_admittance`); and those modes."""
    mass, centre, inertia = properties
    options = settings.options
    count = 3 if settings.objective == "node-cop" else options.n_modes
    modes = _modes(bat, count, settings, warm)
    if settings.objective == "node-cop":
        return abs(barrel_node(modes, 3) - _center_of_percussion(mass, centre, inertia, bat.length,
                                                                 settings.cop_pivot)), modes
    swing = _swing_about(centre, settings.swing, settings.swing_pivot)
    at = np.linspace(centre, _impact_limits(modes, options.spread)[1], _GRID_POINTS)
    admittance = elastic_admittance(modes, at, contact_time=swing.contact_time,
                                    q_factor=_q_factor(swing, options), damping=options.damping,
                                    decay_rate=options.decay_rate, n_modes=count,
                                    pulse=options.pulse, spread=options.spread)
    speeds = recoil_speed(at - centre, admittance, swing, bat_mass=mass, moment_of_inertia=inertia)
    return width_within(at, speeds, settings.fraction), modes


def _modes(bat: Bat, count: int, settings: _Settings, warm: _WarmStart | None) -> NormalModes:
    """The lowest ``count`` modes of ``bat``, refined from the previous evaluation's when close."""
    options = settings.options
    sliced = slice_bat(bat, options.n_slices, scheme=options.scheme, sampling=options.sampling)
    previous = None if warm is None else warm.nearest(count)
    modes = _modes_near(sliced, previous) if previous is not None else None
    modes = modes or modes_of(sliced, count)
    if warm is not None:
        warm.remember(modes)
    return modes


def _center_of_percussion(mass: float, centre: float, inertia: float, length: float,
                          pivot: float) -> float:
    """z_cop = z_cm + I_cm/(M (z_cm - pivot)), m: :func:`batlab.center_of_percussion` from given mass
    properties (kg, m, kg m^2), with its checks (Sec. VI)."""
    if not 0.0 <= pivot < centre:
        raise ValueError(f"`pivot` must satisfy 0 <= pivot < {centre:.6g} (in m); got {pivot:.6g} m")
    z_cop = centre + inertia / (mass * (centre - pivot))
    if z_cop > length:
        raise ValueError(f"the centre of percussion for `pivot` = {pivot:.4g} m lies beyond the barrel "
                         f"end ({z_cop:.4g} m > {length:.4g} m); move the pivot towards the knob")
    return float(z_cop)


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class BatDesign:
    """The result of :func:`design_bat`.

    Attributes
    ----------
    objective, method : str
    seed : int
        The seed of differential evolution (recorded for every method; Nelder-Mead and Powell are
        deterministic and do not use it).
    max_evaluations, evaluations : int
        The budget and the evaluations spent (never more than the budget).
    free : tuple of str
        The parameters varied.
    bounds : Mapping[str, (float, float)]
        Their bounds, m.
    start, shape : batlab.WoodBatShape
        The start and the best design found.
    start_bat, bat : batlab.Bat
        Their bats (density set by the budget's mass).
    start_value, value : float
        The objective's physical value (m) at the start and at the best design.
    improvement : float
        How much the objective improved, m (>= 0: wider, or closer).
    sweet_spot_width : float
        The best design's width within ``fraction`` of its peak exit speed, m (elastic model).
    node, center_of_percussion : float
        The best design's node of mode 3 nearest the barrel and centre of percussion, m.
    history : ndarray, shape (n,)
        The best objective value found after each of the n = ``evaluations`` evaluations, m (the
        first is the start's).
    """

    objective: str
    method: str
    seed: int
    max_evaluations: int
    evaluations: int
    free: tuple[str, ...]
    bounds: Mapping[str, tuple[float, float]]
    start: WoodBatShape
    shape: WoodBatShape
    start_bat: Bat
    bat: Bat
    start_value: float
    value: float
    improvement: float
    sweet_spot_width: float
    node: float
    center_of_percussion: float
    history: np.ndarray = check.frozen_field()


class _BudgetSpent(Exception):
    """Raised inside the objective to stop an optimiser at its evaluation budget."""


@accepts_old_keywords("n_slices", "n_modes", "scheme")
def design_bat(objective: str = "width", *, start: WoodBatShape, budget: Budget,
               free: Sequence[str] = _DEFAULT_FREE, bounds: Mapping[str, tuple[float, float]] | None = None,
               method: str = "nelder-mead", max_evaluations: int = 150, seed: int = 0,
               youngs_modulus: float = 1.2e10, shear_modulus: float = 8.8e8,
               swing: Swing = SWINGS["paper"], swing_pivot: float = SWING_PIVOT, fraction: float = 0.02,
               cop_pivot: float = 0.10, options: ModelOptions | None = None,
               name: str = "designed bat") -> BatDesign:
    """Optimise a few WoodBatShape parameters for one objective, under the rules and a budget.

    Parameters
    ----------
    objective : {"width", "node-cop"}, default "width"
        "width": maximise the width of the impact region within ``fraction`` of the peak exit speed
        (elastic model, ``options.n_modes`` modes, computed afresh for every design; swing about
        ``swing_pivot``). "node-cop": minimise abs(node of mode 3 - centre of percussion), the
        pivot of the centre of percussion at ``cop_pivot``.
    start : WoodBatShape
        The start design; it must satisfy the budget.
    budget : Budget
        Fixed mass (the density follows), moment-of-inertia band, density band, rules.
    free : sequence of str, default: the five of :func:`batlab.fit_bat`
        ("handle_radius", "taper_start_radius", "taper_start", "taper_end", "barrel_radius"). The
        parameters varied (see ``DESIGN_PARAMETERS``); the others keep the start's values.
    bounds : Mapping[str, (float, float)], optional
        Bounds of the free parameters, m; default ``DEFAULT_BOUNDS``. They must contain the start and
        stay within the rules (length, radius).
    method : {"nelder-mead", "powell", "differential-evolution"}, default "nelder-mead"
        scipy.optimize's bounded Nelder-Mead or Powell from the start (deterministic), or differential
        evolution (population 5 per free parameter, Latin-hypercube start with the start design in
        it, seeded with ``seed``, no polishing).
    max_evaluations : int, default 150
        The budget of design evaluations (each a few ms): never exceeded. At least 2 (d + 1) for
        d free parameters, and two generations (10 d) for differential evolution.
    seed : int, default 0
        Seed of differential evolution; the same seed gives the same design.
    youngs_modulus, shear_modulus, swing, swing_pivot, fraction, cop_pivot, options, name
        As for :func:`evaluate_design`.

    Returns
    -------
    BatDesign

    Raises
    ------
    ValueError
        For an unknown objective, method or parameter, bad bounds (low >= high, beyond the rules, not
        containing the start), a start that breaks the budget, or a budget too small for the method.

    Notes
    -----
    The parameters are scaled to [0, 1] by their bounds. An infeasible design (shape out of order,
    rules, density or moment of inertia outside its band) scores 1 + its relative violation, above
    every feasible design, so the best design found is always feasible (the start is). The objective
    is continuous in the parameters: the width is measured with linear interpolation of the exit
    speed between grid points (:func:`width_within`).

    Examples
    --------
    >>> import batlab as bl, batlab.design as design
    >>> budget = design.Budget(mass=0.95, inertia_band=(0.035, 0.040))
    >>> result = design.design_bat("node-cop", start=bl.WoodBatShape(), budget=budget,
    ...                            free=("taper_start",), max_evaluations=12)
    >>> print(result.evaluations <= 12, f"{1e3 * result.start_value:.1f} -> {1e3 * result.value:.1f} mm")
    True 6.8 -> 5.5 mm
    """
    settings = _settings(objective, budget, youngs_modulus, shear_modulus, swing, swing_pivot, fraction,
                         cop_pivot, options, name)
    check.choice("method", method, METHODS)
    if not isinstance(start, WoodBatShape):
        raise TypeError(f"`start` must be a batlab.WoodBatShape; got {type(start).__name__}")
    free, low, high = _free_parameters(free, bounds, start, budget)
    limit = _evaluation_budget(max_evaluations, method, len(free))
    seed = check.whole_number("seed", seed, 0)
    base = dataclasses.asdict(start)
    first = _evaluate(base, settings)
    if not first.feasible:
        raise ValueError(f"`start` must satisfy the budget; it breaks: {'; '.join(first.violations)}")

    def parameters(u):
        return {**base, **dict(zip(free, (low + np.clip(u, 0.0, 1.0) * (high - low)).tolist()))}

    warm = _WarmStart()
    start_u = (np.array([base[name] for name in free]) - low) / (high - low)
    with progress(limit, f"design_bat ({objective}): evaluations") as bar:  # JupyterLab only
        def evaluate(u):
            bar.update()
            return _evaluate(parameters(u), settings, warm)

        tracker = _Tracker(evaluate, limit, first)
        _run(method, tracker, start_u, seed, limit)
    best = tracker.best
    options = settings.options
    if objective == "width":  # the search computed the best design's width and its modes
        node_modes, width = best.modes, best.value
    else:
        node_modes = normal_modes(best.bat, options.n_slices, options.n_modes, scheme=options.scheme,
                                  sampling=options.sampling)
        width = sweet_spot_width(best.bat, swing_about(best.bat, swing, swing_pivot), fraction=fraction,
                                 modes=node_modes, options=options)
    improvement = best.value - first.value if objective == "width" else first.value - best.value
    return BatDesign(objective=objective, method=method, seed=seed, max_evaluations=limit,
                     evaluations=tracker.count, free=free,
                     bounds=types.MappingProxyType({n: (float(a), float(b))
                                                    for n, a, b in zip(free, low, high)}),
                     start=start, shape=best.shape, start_bat=first.bat, bat=best.bat,
                     start_value=first.value, value=best.value, improvement=float(improvement),
                     sweet_spot_width=width, node=barrel_node(node_modes, 3),
                     center_of_percussion=center_of_percussion(best.bat, cop_pivot),
                     history=check.readonly(tracker.history))


def _free_parameters(free, bounds, start: WoodBatShape, budget: Budget):
    """Checked names, lower and upper bounds of the free parameters."""
    names = tuple(free)
    if not names or len(set(names)) != len(names):
        raise ValueError(f"`free` must name one or more distinct parameters; got {list(names)}")
    for name in names:
        check.choice("free", name, DESIGN_PARAMETERS)
    given = DEFAULT_BOUNDS if bounds is None else bounds
    unknown = set(given) - set(DESIGN_PARAMETERS)
    if unknown:
        raise ValueError(f"`bounds` may only name {', '.join(DESIGN_PARAMETERS)}; got {sorted(unknown)}")
    limits = {"length": budget.max_length, "barrel_radius": budget.max_diameter / 2,
              "knob_radius": budget.max_diameter / 2, "handle_radius": budget.max_diameter / 2,
              "taper_start_radius": budget.max_diameter / 2}
    low, high = [], []
    for name in names:
        if name not in given:
            raise ValueError(f"`bounds` must give (low, high) for the free parameter {name!r}")
        a, b = _pair(name, given[name])
        if name in limits and b > limits[name] * (1.0 + 1e-12):
            raise ValueError(f"bounds of `{name}` must stay within the rules ({name} <= "
                             f"{limits[name]:.6g} m); got high = {b:.6g} m")
        value = getattr(start, name)
        if not a <= value <= b:
            raise ValueError(f"bounds of `{name}` must contain the start ({a:.6g} <= {name} <= {b:.6g} "
                             f"m); got {value:.6g} m")
        low.append(a)
        high.append(b)
    return names, np.array(low), np.array(high)


def _pair(name: str, pair) -> tuple[float, float]:
    try:
        a, b = (float(value) for value in pair)
    except (TypeError, ValueError):
        raise ValueError(f"bounds of `{name}` must be a pair (low, high) in m; got {pair!r}") from None
    if not (math.isfinite(a) and math.isfinite(b) and 0.0 < a < b):
        raise ValueError(f"bounds of `{name}` must satisfy 0 < low < high (in m); got ({a:.6g}, {b:.6g})")
    return a, b


def _evaluation_budget(max_evaluations, method: str, dimension: int) -> int:
    needed = 2 * _DE_POPULATION * dimension if method == "differential-evolution" else 2 * (dimension + 1)
    limit = check.whole_number("max_evaluations", max_evaluations, 1)
    if limit < needed:
        raise ValueError(f"`max_evaluations` must be at least {needed} for {method!r} with {dimension} "
                         f"free parameters; got {limit}")
    return limit


class _Tracker:
    """Counts evaluations (stopping at the budget), remembers each point's result and the best."""

    def __init__(self, evaluate, limit: int, first: DesignEvaluation):
        self._evaluate, self._limit = evaluate, limit
        self._seen: dict[tuple, float] = {}
        self.count, self.best, self.history = 1, first, [first.value]

    def __call__(self, u) -> float:
        key = tuple(np.round(np.clip(u, 0.0, 1.0), 12))
        if key in self._seen:
            return self._seen[key]
        if self.count >= self._limit:
            raise _BudgetSpent
        result = self._evaluate(np.asarray(key))
        self.count += 1
        self._seen[key] = result.score
        if result.score < self.best.score:
            self.best = result
        self.history.append(self.best.value)
        return result.score


def _run(method: str, tracker: _Tracker, start_u: np.ndarray, seed: int, limit: int) -> None:
    dimension = start_u.size
    unit_box = [(0.0, 1.0)] * dimension
    tracker._seen[tuple(np.round(start_u, 12))] = tracker.best.score
    try:
        if method == "nelder-mead":
            steps = np.where(start_u + _SIMPLEX_STEP <= 1.0, _SIMPLEX_STEP, -_SIMPLEX_STEP)
            simplex = np.vstack([start_u, start_u + np.diag(steps)])
            minimize(tracker, start_u, method="Nelder-Mead", bounds=unit_box,
                     options={"initial_simplex": simplex, "maxfev": limit, "xatol": 1e-4,
                              "fatol": 1e-6})
        elif method == "powell":
            minimize(tracker, start_u, method="Powell", bounds=unit_box,
                     options={"maxfev": limit, "xtol": 1e-4, "ftol": 1e-6})
        else:
            population = _DE_POPULATION
            generations = limit // (population * dimension) - 1
            differential_evolution(tracker, unit_box, maxiter=generations, popsize=population,
                                   rng=np.random.default_rng(seed), x0=start_u, polish=False, tol=0.0,
                                   init="latinhypercube", updating="immediate")
    except _BudgetSpent:
        pass
