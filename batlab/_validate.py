"""Small validators shared by every stage: each names the argument, the allowed range and the value.

They raise :class:`ValueError` (or :class:`TypeError` for a wrong kind of object) with messages of the
form ``"impact point `at` must lie on the bat (0 <= at <= 0.864 m); got 0.91 m"``.

Three more things live here, each written once for the whole package:

* **Unit slips.** A value that is legal but outside the physical range of bats and balls (a bat 34 m
  long, a modulus of 12 Pa, a contact time of 1.5 s) is most likely a unit slip. It gets a
  :class:`UnitWarning` (a :class:`UserWarning`) that names the likely slip and the fix. The ranges are
  the named constants below, each with its source. A deliberate non-bat test bed silences them with
  the standard filter, ``warnings.simplefilter("ignore", batlab.UnitWarning)`` (or
  ``warnings.catch_warnings()`` around the cell).
* **Sizes.** :func:`memory` refuses a request whose estimated memory exceeds :data:`MEMORY_LIMIT`.
* **Immutability.** :func:`frozen` turns an array (or a sparse matrix, or a mapping of them) into one
  whose WRITEABLE flag can never be switched back on (a view of an immutable ``bytes`` buffer), and
  :func:`frozen_field` is the dataclass field that stores it and hands out a fresh read-only view on
  every access, so nothing a caller does to the returned array reaches the frozen object.
"""

from __future__ import annotations

import contextlib
import contextvars
import dataclasses
import functools
import math
import os
import sys
import types
import warnings
from collections.abc import Iterable, Mapping

import numpy as np
import scipy.sparse as sparse

__all__ = [
    "real_number",
    "finite_float",
    "positive_float",
    "in_range",
    "choice",
    "whole_number",
    "finite_array",
    "numbers",
    "flag",
    "instance",
    "UnitWarning",
    "warn_unit",
    "quiet_units",
    "bat_geometry",
    "bat_material",
    "contact_time",
    "memory",
    "frozen",
    "readonly",
    "float_or_readonly",
    "frozen_together",
    "frozen_csr",
    "new_frozen",
    "deferred",
    "frozen_field",
    "caller_level",
]


def _show(value: object) -> str:
    """Format a received value for an error message."""
    if isinstance(value, float):
        return f"{value:.6g}"
    return repr(value)


def _kind(value: object) -> str:
    return type(value).__name__


def real_number(name: str, value: object, unit: str = "") -> float:
    """Return ``value`` as a float (NaN and inf included), or a TypeError if it is not one real
    number (a bool, a string or an array is refused, never converted)."""
    if isinstance(value, (bool, np.bool_, str, bytes)):
        raise TypeError(f"`{name}` must be a real number{_unit(unit)}; got {value!r}")
    if isinstance(value, np.ndarray) and value.ndim > 0:
        raise TypeError(f"`{name}` must be a single real number{_unit(unit)}; got an array of shape "
                        f"{value.shape}")
    try:
        return float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise TypeError(f"`{name}` must be a real number{_unit(unit)}; got {value!r}") from None


def finite_float(name: str, value: object, unit: str = "") -> float:
    """Return ``value`` as a float, or raise if it is not a finite real number."""
    number = real_number(name, value, unit)
    if not math.isfinite(number):
        raise ValueError(f"`{name}` must be a finite number{_unit(unit)}; got {_show(number)}")
    if abs(number) > LARGEST:
        raise ValueError(f"`{name}` must be a number of sensible size (abs({name}) <= {LARGEST:.0e}"
                         f"{_suffix(unit)}: no quantity of bats and balls comes near, and its powers "
                         f"overflow double precision); got {_show(number)}{_suffix(unit)}")
    return number


#: The largest magnitude a single number may have (SI units): no quantity of bats and balls comes
#: near it, and squares, cubes and fourth powers of anything larger overflow double precision.
LARGEST = 1e60


def positive_float(name: str, value: object, unit: str = "", *, allow_inf: bool = False) -> float:
    """Return ``value`` as a float > 0 (optionally +inf), or raise naming ``name``."""
    if allow_inf and not isinstance(value, (bool, np.bool_, str)):
        try:
            if float(value) == math.inf:  # type: ignore[arg-type]
                return math.inf
        except (TypeError, ValueError):
            pass
    number = finite_float(name, value, unit)
    if number <= 0.0:
        right = "<=" if allow_inf else "<"
        raise ValueError(f"`{name}` must be positive (0 < {name} {right} inf{_suffix(unit)}); "
                         f"got {_show(number)}{_suffix(unit)}")
    return number


def in_range(name: str, value: object, low: float, high: float, unit: str = "", *,
             low_open: bool = False, high_open: bool = False, what: str = "") -> float:
    """Return ``value`` as a float inside [low, high] (ends open on request), or raise."""
    number = finite_float(name, value, unit)
    too_low = number <= low if low_open else number < low
    too_high = number >= high if high_open else number > high
    if too_low or too_high:
        left = "<" if low_open else "<="
        right = "<" if high_open else "<="
        subject = f"{what} `{name}`" if what else f"`{name}`"
        raise ValueError(f"{subject} must satisfy {low:.6g} {left} {name} {right} {high:.6g}"
                         f"{_unit(unit)}; got {_show(number)}{_suffix(unit)}")
    return number


def choice(name: str, value: object, allowed: Iterable[str]) -> str:
    """Return ``value`` if it is one of ``allowed``, or raise listing the options."""
    options = tuple(allowed)
    listed = ", ".join(repr(option) for option in options)
    if not isinstance(value, str):
        raise TypeError(f"`{name}` must be one of {listed} (a str); got {_kind(value)} {value!r}")
    if value not in options:
        raise ValueError(f"`{name}` must be one of {listed}; got {value!r}")
    return str(value)


def whole_number(name: str, value: object, low: int, high: int | None = None,
                 why: str = "") -> int:
    """Return ``value`` as an int in [low, high], or raise (``why`` explains the bounds).

    A float (even 3.0) is refused, never truncated: a mode number or a count is a whole number.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"`{name}` must be a whole number; got {value!r}")
    number = int(value)
    if number < low or (high is not None and number > high):
        upper = "" if high is None else f" <= {high}"
        reason = f" ({why})" if why else ""
        raise ValueError(f"`{name}` must satisfy {low} <= {name}{upper}{reason}; got {number}")
    return number


def finite_array(name: str, values: object, unit: str = "", *, ndim: int = 1) -> np.ndarray:
    """Return ``values`` as a float array of the given dimension with no NaN or inf, or raise."""
    if values is None or isinstance(values, (str, bytes)):
        raise TypeError(f"`{name}` must be an array of real numbers{_unit(unit)}; got {values!r}")
    try:
        array = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"`{name}` must be an array of real numbers{_unit(unit)} (one number per "
                        f"entry, all rows the same length); got {values!r}") from None
    if array.ndim != ndim:
        raise ValueError(f"`{name}` must be a {ndim}-dimensional array; got shape {array.shape}")
    bad = ~np.isfinite(array)
    if bad.any():
        index = int(np.flatnonzero(bad)[0])
        raise ValueError(f"`{name}` must hold finite numbers{_unit(unit)}; "
                         f"got {array.flat[index]} at index {index}")
    return array


def numbers(name: str, values: object, unit: str = "", *, what: str = "") -> np.ndarray:
    """``values`` (a number, or an array of numbers of any shape) as a float array, else a TypeError
    ``"<what> `name` must be a number or an array of numbers (in <unit>); got ..."``.

    A bool, a string, bytes or None is refused, never converted (``True`` is not 1 m).
    """
    def refused() -> TypeError:  # built only on failure: repr of a large array is slow
        subject = f"{what} `{name}`" if what else f"`{name}`"
        return TypeError(f"{subject} must be a number or an array of numbers{_unit(unit)}; "
                         f"got {values!r}")

    if values is None or isinstance(values, (str, bytes, bool, np.bool_)):
        raise refused()
    try:
        return np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise refused() from None


def flag(name: str, value: object) -> bool:
    """Return ``value`` if it is a bool (numpy's too), else raise: a string "False" is not False."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"`{name}` must be True or False; got {_kind(value)} {value!r}")
    return bool(value)


def _unit(unit: str) -> str:
    return f" (in {unit})" if unit else ""


def _suffix(unit: str) -> str:
    return f" {unit}" if unit else ""


# --------------------------------------------------------------------------------------------------
# The right kind of object: what was expected, and how to get it from what was passed
_HOW = {
    ("Bat", "NormalModes"): "its bat is `modes.bat`",
    ("Bat", "SlicedBat"): "its bat is `sliced.bat`",
    ("Bat", "ImpactResponse"): "its bat is `response.modes.bat`",
    ("Bat", "WoodBatShape"): "build one with `shape.bat(density=..., youngs_modulus=..., "
                             "shear_modulus=...)`",
    ("Bat", "BatFit"): "the fitted bat is `fit.bat`",
    ("NormalModes", "Bat"): "compute them with `bl.normal_modes(bat)`",
    ("NormalModes", "SlicedBat"): "compute them with `bl.modes_of(sliced, n_modes)`",
    ("NormalModes", "ImpactResponse"): "its modes are `response.modes`",
    ("SlicedBat", "Bat"): "slice it with `bl.slice_bat(bat)`",
    ("SlicedBat", "NormalModes"): "its slicing is `modes.sliced`",
    ("ImpactResponse", "NormalModes"): "compute one with `bl.impact(modes, at)`",
    ("ImpactResponse", "Bat"): "compute one with `bl.impact(bl.normal_modes(bat), at)`",
    ("Swing", "Ball"): "the ball's mass and COR are the Swing's; pass the Ball as `ball=`",
    ("Swing", "dict"): "build one with `bl.Swing(**values)`",
    ("Ball", "Swing"): "build one with `batlab.coupled.Ball.for_swing(swing)`",
}


def instance(name: str, value: object, expected: type, *, optional: bool = False):
    """Return ``value`` if it is an ``expected`` (or None when ``optional``), else a TypeError that
    says what was expected and, for the usual mix-ups, how to get it from what was passed."""
    if isinstance(value, expected) or (optional and value is None):
        return value
    wanted, got = expected.__name__, _kind(value)
    how = _HOW.get((wanted, got))
    hint = f" ({how})" if how else ""
    none = " or None" if optional else ""
    raise TypeError(f"`{name}` must be a batlab.{wanted}{none}; got a {got}{hint}")


# --------------------------------------------------------------------------------------------------
# The physical range of bats and balls. Outside it a value is legal but most likely a unit slip: a
# UnitWarning names the slip and the fix. Each limit sits well outside the real range (so no real bat,
# ball or swing is flagged) and well inside the range a slip produces (so the slips are caught).
#
# Bat length. Official Baseball Rules (MLB, 2023 ed.) 3.02(a): at most 42 in = 1.07 m; youth and
# tee-ball bats are 24-32 in. In inches a bat is 24-42 "m" long, in cm 61-107, in mm 610-1070.
MAX_LENGTH = 10.0  # m
# Barrel radius over length. OBR 3.02(a): at most 2.61 in diameter (2.75 in before 2010; USA
# Baseball youth bats up to 2 5/8 in). The stubbiest real bat, a 2.75 in barrel on a 26 in youth bat,
# has R_max/L = 0.053; a diameter given where the radius goes doubles a bat's 0.03-0.045 to 0.06-0.09.
# (Uniform rods and tubes are test beds of exact beam theory, not bats, and are not checked.)
MAX_RADIUS_OVER_LENGTH = 0.06
# Young's modulus. USDA Forest Products Laboratory, Wood Handbook, FPL-GTR-190 (2010), Table 5-3:
# woods along the grain 6-20 GPa, balsa about 3 GPa; aluminium alloys 69-72 GPa (ASM Handbook vol. 2).
# A modulus in GPa gives 3-200 Pa, in MPa 3e3-2e5 Pa, in psi (1 psi = 6895 Pa) 4e5-3e7 Pa.
MIN_YOUNGS_MODULUS = 1e8  # Pa
# Shear modulus. Wood Handbook Table 5-4: G_LR and G_LT of woods are E_L/20 to E_L/10, 0.2-1.5 GPa
# (balsa about 0.15 GPa); aluminium alloys 26-27 GPa. In GPa they read 0.2-27 Pa.
MIN_SHEAR_MODULUS = 1e7  # Pa
# Density. Wood Handbook Table 5-3: balsa, the lightest wood, about 160 kg/m^3; bat woods 550-800;
# aluminium alloys 2700-2810, titanium 4500, steel 7850. In g/cm^3 these read 0.16-7.9, in lb/ft^3
# (1 lb/ft^3 = 16.02 kg/m^3) 10-490. (A unit density, density = 1, is a legitimate device for mass
# properties: the density is checked only where it changes an answer, frequencies or recoil.)
MIN_DENSITY = 50.0  # kg/m^3
# Ball mass. OBR 3.01: 5-5.25 oz = 0.142-0.149 kg; softballs 6.25-7 oz = 0.18-0.20 kg. In ounces a
# ball weighs 5-7 "kg", in grams 142-200.
MAX_BALL_MASS = 1.0  # kg
# Pitch speed. The fastest pitch measured is 105.8 mph = 47.3 m/s (A. Chapman, 24 Sept 2010, PITCHf/x).
# In mph a pitch reads 60-106 m/s (a typical 90 mph pitch: 90 m/s).
MAX_PITCH_SPEED = 60.0  # m/s (134 mph)
# Bat speed. MLB Statcast bat tracking (2024): the fastest swings move the barrel's sweet spot at
# 85-90 mph = 38-40 m/s, and the centre of mass moves slower (the paper: u = 16 m/s, Sec. VIII 24 m/s).
MAX_BAT_SPEED = 45.0  # m/s (100 mph)
# Angular speed. The paper's swings turn at 34 and 51 rad/s; a 40 m/s barrel 0.6 m from the hands turns
# at 67 rad/s. In rpm (1 rpm = 0.105 rad/s) 34 rad/s reads 325, in degrees per second 1950.
MAX_ANGULAR_SPEED = 150.0  # rad/s
# Contact time. The paper: 1.5 ms; Adair (The Physics of Baseball, 3rd ed. 2002) 0.6-0.7 ms; Nathan,
# Am. J. Phys. 68, 979 (2000): about 0.6-0.7 ms in a hit, ~1 ms and longer at low speed. In ms a contact
# time reads 0.5-2 "s"; in microseconds 500-2000.
MAX_CONTACT_TIME = 0.02  # s
# Approach speed of ball and bat surface (a wall's speed): at most MAX_PITCH_SPEED + MAX_BAT_SPEED.
MAX_APPROACH_SPEED = MAX_PITCH_SPEED + 2 * MAX_BAT_SPEED  # m/s (the barrel end moves faster than u)

#: The estimated memory above which a request is refused, bytes (2 GiB).
MEMORY_LIMIT = 2 * 2**30


class UnitWarning(UserWarning):
    """A value outside the physical range of bats and balls: most likely a unit slip.

    The message names the value, the range and the likely fix (e.g. ``"length 34 m ...: inches? use
    bl.inches_to_m"``). For a deliberate non-bat test bed (a 2 m rod, a modulus of 1 Pa), silence it
    with the standard filter: ``warnings.simplefilter("ignore", batlab.UnitWarning)``.
    """


_QUIET = contextvars.ContextVar("batlab_quiet_units", default=False)
_PACKAGE = os.path.dirname(os.path.abspath(__file__)) + os.sep
_DATACLASS_FILES = ("<string>", dataclasses.__file__)  # a generated __init__, dataclasses.replace


@contextlib.contextmanager
def quiet_units():
    """Within the block, :func:`warn_unit` says nothing (for batlab's own intermediate objects)."""
    token = _QUIET.set(True)
    try:
        yield
    finally:
        _QUIET.reset(token)


def caller_level() -> int:
    """The ``stacklevel`` that attributes a warning issued by the caller of this function to the
    first frame outside batlab (and outside a generated dataclass ``__init__`` or
    :func:`dataclasses.replace`): the user's line, so that a notebook shows it."""
    frame, level = sys._getframe(1), 1
    while frame is not None and (frame.f_code.co_filename.startswith(_PACKAGE)
                                 or frame.f_code.co_filename in _DATACLASS_FILES):
        frame, level = frame.f_back, level + 1
    return level


def warn_unit(message: str) -> None:
    """Issue a :class:`UnitWarning`, attributed to the first caller outside batlab."""
    if _QUIET.get():
        return
    warnings.warn(message, UnitWarning, stacklevel=caller_level())


_SILENCE = "(silence for a deliberate test bed: warnings.simplefilter('ignore', bl.UnitWarning))"


def bat_geometry(length: float, largest_radius: float, uniform: bool) -> None:
    """Warn about a bat given in inches (or cm, mm) or with diameters where the radii go."""
    if length > MAX_LENGTH:
        warn_unit(f"bat length {length:.4g} m is beyond any bat's (at most 42 in = 1.07 m by the "
                  f"rules): inches? use bl.inches_to_m (or cm, mm: divide by 100, 1000) {_SILENCE}")
    elif not uniform and largest_radius > MAX_RADIUS_OVER_LENGTH * length:
        warn_unit(f"bat radius {largest_radius:.4g} m is {largest_radius / length:.1%} of the length "
                  f"{length:.4g} m; no bat's exceeds {MAX_RADIUS_OVER_LENGTH:.0%} (a 2.75 in barrel "
                  f"on a 26 in bat): diameters given where the radii go? halve them {_SILENCE}")


def bat_material(bat) -> None:
    """Warn about a density in g/cm^3 or moduli in GPa (or MPa, psi) where they change an answer."""
    if bat.density < MIN_DENSITY:
        warn_unit(f"density {bat.density:.4g} kg/m^3 is below any bat material's (balsa 160, woods "
                  f"550-800, aluminium 2810 kg/m^3): g/cm^3? multiply by 1000 (lb/ft^3: by 16.02) "
                  f"{_SILENCE}")
    if bat.youngs_modulus < MIN_YOUNGS_MODULUS:
        warn_unit(f"youngs_modulus {bat.youngs_modulus:.4g} Pa is below any bat material's (woods "
                  f"6-20 GPa, aluminium 70 GPa): GPa? multiply by 1e9 (MPa: by 1e6, psi: by 6895) "
                  f"{_SILENCE}")
    if bat.shear_modulus < MIN_SHEAR_MODULUS:
        warn_unit(f"shear_modulus {bat.shear_modulus:.4g} Pa is below any bat material's (woods "
                  f"0.2-1.5 GPa, aluminium 27 GPa): GPa? multiply by 1e9 (MPa: by 1e6) {_SILENCE}")


def contact_time(name: str, value: float) -> None:
    """Warn about a contact time given in ms or microseconds (they last 0.5-2 ms)."""
    if value > MAX_CONTACT_TIME:
        warn_unit(f"`{name}` {value:.4g} s is far longer than a ball's contact with a bat (0.5-2 ms): "
                  f"in ms? use {value:g}e-3 s (microseconds: {value:g}e-6 s) {_SILENCE}")


def memory(name: str, value: object, estimate: float, fix: str) -> None:
    """Refuse ``value`` of ``name`` when its estimated memory ``estimate`` (bytes) is too large."""
    if estimate > MEMORY_LIMIT:
        raise ValueError(f"`{name}` = {value} would need about {estimate / 2**30:.3g} GiB of memory; "
                         f"batlab refuses more than {MEMORY_LIMIT / 2**30:.3g} GiB: {fix}")


# --------------------------------------------------------------------------------------------------
# Immutability
def _is_frozen(array: np.ndarray) -> bool:
    """True for an array that can never be written: a view of an immutable bytes buffer.

    (Every array between it and the buffer is read-only then: numpy refuses to make a view of a
    read-only buffer writeable, so only the array's own flag is read.)
    """
    base = array.base
    while isinstance(base, np.ndarray):
        base = base.base
    return isinstance(base, bytes) and not array.flags.writeable


def _frozen_array(values) -> np.ndarray:
    array = np.asarray(values)
    if array.dtype == object:
        raise TypeError("an array field must hold numbers; got an object array")
    if _is_frozen(array):
        return array
    contiguous = np.ascontiguousarray(array)
    return np.frombuffer(contiguous.tobytes(), dtype=contiguous.dtype).reshape(contiguous.shape)


def frozen(value):
    """A copy of ``value`` that cannot be changed, all the way down.

    An ndarray becomes a view of an immutable ``bytes`` buffer (its WRITEABLE flag cannot be set
    again); a scipy sparse matrix becomes a CSR matrix whose data and index arrays are such views; a
    mapping becomes a read-only mapping of frozen values. Anything else is returned as it is.
    """
    if isinstance(value, np.ndarray):
        return _frozen_array(value)
    if sparse.issparse(value):
        parts = (value.data, value.indices, value.indptr) if value.format == "csr" else ()
        if parts and all(_is_frozen(part) for part in parts):
            return value
        matrix = sparse.csr_matrix(value)  # a new matrix for any other format
        if not matrix.has_canonical_format:
            matrix = matrix.copy()  # never sort or sum the caller's arrays in place
            matrix.sum_duplicates()
        return _csr(_frozen_array(matrix.data), _frozen_array(matrix.indices),
                    _frozen_array(matrix.indptr), matrix.shape)
    if isinstance(value, Mapping):
        return types.MappingProxyType({key: frozen(item) for key, item in value.items()})
    return value


def readonly(values, dtype=None) -> np.ndarray:
    """``values`` (an array or anything :func:`numpy.asarray` takes) as a frozen array, optionally
    converted to ``dtype``: batlab's one helper for the read-only arrays its results hold."""
    return _frozen_array(np.asarray(values, dtype=dtype))


def float_or_readonly(values) -> float | np.ndarray:
    """A Python float for a 0-d result (one point in, one number out), else a read-only float array
    of the same shape (an array in, an array of its shape out)."""
    values = np.asarray(values, dtype=float)
    return float(values) if values.ndim == 0 else readonly(values)


def _fresh(value):
    """A new read-only view of a frozen value: what a caller does to it cannot reach the original."""
    if isinstance(value, np.ndarray):
        return value.view()
    if sparse.issparse(value):
        return _csr(value.data.view(), value.indices.view(), value.indptr.view(), value.shape)
    if isinstance(value, types.MappingProxyType):
        return types.MappingProxyType({key: _fresh(item) for key, item in value.items()})
    return value


def frozen_together(*arrays: np.ndarray) -> tuple[np.ndarray, ...]:
    """:func:`frozen` of each of ``arrays`` (ndarrays of one numeric dtype), in one copy: views of one
    immutable ``bytes`` buffer, each of its array's shape (for a constructor freezing many arrays)."""
    dtype = np.result_type(*arrays)
    if dtype == object:
        raise TypeError("an array field must hold numbers; got an object array")
    sizes = [array.size for array in arrays]
    flat = np.empty(sum(sizes), dtype=dtype)  # filled in place: cheaper than np.concatenate
    start = 0
    for array, size in zip(arrays, sizes):
        flat[start:start + size] = array.reshape(-1)
        start += size
    buffer = np.frombuffer(flat.tobytes(), dtype=dtype)
    views, start = [], 0
    for array, size in zip(arrays, sizes):
        view = buffer[start:start + size]
        views.append(view if array.ndim == 1 else view.reshape(array.shape))
        start += size
    return tuple(views)


class _Deferred:
    """The value of a :func:`frozen_field`, made on its first access as ``frozen(make(*args))``
    (``make`` a module-level function, so the instance still pickles; ``args`` frozen)."""

    __slots__ = ("make", "args")

    def __init__(self, make, *args):
        self.make, self.args = make, args

    def __reduce__(self):
        return (_Deferred, (self.make, *self.args))


def deferred(make, *args) -> _Deferred:
    """A frozen field's value for :func:`new_frozen`, computed on first access: ``make(*args)``,
    frozen (for a derived value most callers never read, e.g. a matrix also held in another form)."""
    return _Deferred(make, *args)


def new_frozen(cls, **values):
    """An instance of the frozen dataclass ``cls`` holding ``values``, one for every field, made
    without running its ``__init__`` (for batlab's own constructors on hot paths, which pass checked
    values): each :func:`frozen_field` must get an array or CSR matrix that is frozen already."""
    names, frozen_names = _field_names(cls)
    if values.keys() != names:
        raise TypeError(f"{cls.__name__} needs exactly the fields {sorted(names)}; got {sorted(values)}")
    instance = object.__new__(cls)
    state = instance.__dict__
    for name, value in values.items():
        if name in frozen_names:
            if type(value) is _Deferred:
                ok = all(_is_frozen(part) for part in value.args if isinstance(part, np.ndarray))
            elif type(value) is np.ndarray:
                ok = _is_frozen(value)
            else:
                ok = (sparse.issparse(value) and _is_frozen(value.data) and _is_frozen(value.indices)
                      and _is_frozen(value.indptr))
            if not ok:
                raise ValueError(f"`{name}` must be frozen already (check.frozen)")
            state["_frozen_" + name] = value
        else:
            state[name] = value
    return instance


@functools.lru_cache(maxsize=None)
def _field_names(cls) -> tuple[frozenset, frozenset]:
    """The names of the fields of dataclass ``cls``, and of those that are frozen fields."""
    fields = dataclasses.fields(cls)
    frozen_names = {field.name for field in fields
                    if isinstance(cls.__dict__.get(field.name), _FrozenField)
                    or isinstance(field.default, _FrozenField)}
    return frozenset(field.name for field in fields), frozenset(frozen_names)


def frozen_csr(data: np.ndarray, indices: np.ndarray, indptr: np.ndarray, shape) -> sparse.csr_matrix:
    """The frozen CSR matrix on ``data``, ``indices`` and ``indptr``, which must be frozen already
    and in canonical form (sorted indices, no duplicates): built without a copy or a check of the
    pattern (for batlab's own matrices, whose pattern is right by construction)."""
    if not (_is_frozen(data) and _is_frozen(indices) and _is_frozen(indptr)):
        raise ValueError("frozen_csr takes frozen arrays (check.frozen)")
    return _csr(data, indices, indptr, shape)


def _csr(data, indices, indptr, shape) -> sparse.csr_matrix:
    """A canonical CSR matrix on exactly these arrays (no copy, nothing sorted or summed in place).

    Made as a shallow copy of an empty matrix of that shape (what scipy's constructor sets up,
    made once), its arrays then replaced: the constructor's checks cost far more than the matrix.
    """
    template = _empty_csr(tuple(int(size) for size in shape), data.dtype)
    matrix = type(template).__new__(type(template))
    matrix.__dict__.update(template.__dict__)
    matrix.data, matrix.indices, matrix.indptr = data, indices, indptr
    matrix.has_sorted_indices = True
    matrix.has_canonical_format = True
    return matrix


@functools.lru_cache(maxsize=32)
def _empty_csr(shape: tuple[int, int], dtype: np.dtype) -> sparse.csr_matrix:
    return sparse.csr_matrix(shape, dtype=dtype)


class _FrozenField:
    """A dataclass field holding a frozen array (or sparse matrix, or mapping of them).

    Setting it (the dataclass ``__init__`` does, once) stores :func:`frozen` of the value; reading it
    returns a fresh read-only view, so reshaping or rebinding the attributes of what was returned
    cannot change the object.
    """

    def __set_name__(self, owner, name: str) -> None:
        self._name, self._key = name, f"_frozen_{name}"

    def __get__(self, instance, owner=None):
        if instance is None:  # dataclasses asks the class for a default: there is none
            raise AttributeError(self._name)
        stored = instance.__dict__[self._key]
        if type(stored) is _Deferred:  # made now, once
            stored = instance.__dict__[self._key] = frozen(stored.make(*stored.args))
        if type(stored) is np.ndarray:
            if stored.flags.writeable:  # e.g. after copy.deepcopy, which copies the buffer
                stored = instance.__dict__[self._key] = frozen(stored)
            return stored.view()
        return _fresh(stored)

    def __set__(self, instance, value) -> None:
        if value is self:  # the dataclass default of a repr=False field: the argument was missing
            raise TypeError(f"{type(instance).__name__}() missing required keyword-only argument: "
                            f"'{self._name}'")
        instance.__dict__[self._key] = frozen(value)


def frozen_field(*, repr: bool = True):  # noqa: A002 - the dataclasses keyword
    """A frozen array field for a (frozen) dataclass: ``z: np.ndarray = frozen_field()``."""
    descriptor = _FrozenField()
    return descriptor if repr else dataclasses.field(default=descriptor, repr=False)
