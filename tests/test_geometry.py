"""Mass properties of a bat against closed forms: cylinder, cone frustum, hollow tube.

Tolerances: batlab's Gauss quadrature is exact for the PCHIP profile (R^4 of a cubic has degree 12,
7 points are exact to degree 13), so what separates it from a closed form is round-off alone: R^4
carries 4 ulps, a sum over the 7 nodes of each interval and the intervals a few more, and the closed
forms their own few: about 20-50 ulps, so 1e-14 (45 ulps) for mass and centre of mass and 1e-13 for
the moments (z^2 terms, and their cancellation about the centre of mass). Comparisons with scipy's
adaptive ``quad`` add its stopping tolerance, epsrel = 1e-13.
"""

import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import quad

import batlab as bl
from batlab.geometry import _pchip_coefficients

LENGTH = 0.864  # m
ASH = {"density": 700.0, "youngs_modulus": 1.2e10, "shear_modulus": 8.8e8}  # kg/m^3, Pa, Pa


def frustum_integral(r0, r1, length, power, z_power=0):
    """int_0^L R(z)^power z^z_power dz for R linear from r0 to r1, in closed form by expanding R."""
    slope = (r1 - r0) / length
    return sum(math.comb(power, k) * r0 ** (power - k) * slope**k * length ** (k + z_power + 1)
               / (k + z_power + 1) for k in range(power + 1))


def test_uniform_rod_mass_properties_are_the_cylinder_formulas():
    radius, rho = 0.03, ASH["density"]
    rod = bl.Bat.uniform(length=LENGTH, radius=radius, **ASH)
    mass = rho * math.pi * radius**2 * LENGTH
    assert rod.mass == pytest.approx(mass, rel=1e-14)
    assert rod.center_of_mass == pytest.approx(LENGTH / 2, rel=1e-14)
    # a disc's own inertia about its diameter: m R^2/4
    assert rod.moment_of_inertia() == pytest.approx(mass * (LENGTH**2 / 12 + radius**2 / 4), rel=1e-13)
    assert rod.moment_of_inertia(0.0) == pytest.approx(mass * (LENGTH**2 / 3 + radius**2 / 4), rel=1e-13)
    np.testing.assert_allclose(rod.area([0.0, 0.4, LENGTH]), math.pi * radius**2, rtol=1e-15)
    np.testing.assert_allclose(rod.area_moment([0.0, 0.4]), math.pi * radius**4 / 4, rtol=1e-15)


def test_cone_frustum_volume_centroid_and_inertia_closed_forms(taper):
    r0, r1 = 0.012, 0.033
    rho = ASH["density"]
    volume = math.pi * LENGTH * (r0**2 + r0 * r1 + r1**2) / 3  # frustum volume
    centroid = LENGTH * (r0**2 + 2 * r0 * r1 + 3 * r1**2) / (4 * (r0**2 + r0 * r1 + r1**2))
    assert taper.mass == pytest.approx(rho * volume, rel=1e-14)
    assert taper.center_of_mass == pytest.approx(centroid, rel=1e-14)
    about_knob = rho * math.pi * (frustum_integral(r0, r1, LENGTH, 2, z_power=2)
                                  + frustum_integral(r0, r1, LENGTH, 4) / 4)
    assert taper.moment_of_inertia(0.0) == pytest.approx(about_knob, rel=1e-13)
    disc_only = rho * math.pi * (r1**5 - r0**5) / (20 * (r1 - r0) / LENGTH)  # int rho pi R^4/4 dz
    assert disc_only == pytest.approx(rho * math.pi * frustum_integral(r0, r1, LENGTH, 4) / 4, rel=1e-14)
    np.testing.assert_allclose(taper.radius([0.0, LENGTH / 2, LENGTH]), [r0, (r0 + r1) / 2, r1],
                               rtol=1e-15)


def test_hollow_tube_area_moment_and_mass_properties():
    outer, inner, rho = 0.03, 0.027, 2700.0
    tube = bl.Bat.from_profile([0.0, LENGTH], [outer, outer], inner_radius=[inner, inner],
                               density=rho, youngs_modulus=7e10, shear_modulus=2.6e10)
    assert tube.is_hollow
    assert tube.area(0.3) == pytest.approx(math.pi * (outer**2 - inner**2), rel=1e-14)
    assert tube.area_moment(0.3) == pytest.approx(math.pi * (outer**4 - inner**4) / 4, rel=1e-14)
    mass = rho * math.pi * (outer**2 - inner**2) * LENGTH
    assert tube.mass == pytest.approx(mass, rel=1e-14)
    assert tube.center_of_mass == pytest.approx(LENGTH / 2, rel=1e-14)
    expected = mass * (LENGTH**2 / 12 + (outer**2 + inner**2) / 4)  # annulus disc: m (Ro^2 + Ri^2)/4
    assert tube.moment_of_inertia() == pytest.approx(expected, rel=1e-13)


def test_parallel_axis_theorem(stand_in_bat):
    bat = stand_in_bat
    about_centre = bat.moment_of_inertia()
    for pivot in (0.0, 0.1, 0.35, bat.center_of_mass, 0.7, LENGTH):
        shifted = about_centre + bat.mass * (pivot - bat.center_of_mass) ** 2
        assert bat.moment_of_inertia(pivot) == pytest.approx(shifted, rel=1e-13)
    assert about_centre < min(bat.moment_of_inertia(p) for p in (0.0, 0.1, 0.7))


def test_mass_properties_agree_with_adaptive_quadrature_of_the_profile(stand_in_bat):
    bat = stand_in_bat
    rho = bat.density
    knots = list(bat.profile_z[1:-1])
    mass = rho * quad(bat.area, 0.0, bat.length, points=knots, epsabs=0, epsrel=1e-13)[0]
    moment = rho * quad(lambda z: bat.area(z) * (z - 0.1) ** 2 + bat.area_moment(z), 0.0, bat.length,
                        points=knots, epsabs=0, epsrel=1e-13)[0]
    assert bat.mass == pytest.approx(mass, rel=1e-12)  # quad's epsrel 1e-13, with a margin of 10
    assert bat.moment_of_inertia(0.1) == pytest.approx(moment, rel=1e-12)


@pytest.mark.parametrize("n_slices", [4, 7, 75, 301])
def test_slice_masses_and_inertias_add_up_whatever_the_slicing(stand_in_bat, n_slices):
    bat = stand_in_bat
    sliced = bl.slice_bat(bat, n_slices, scheme="consistent")
    assert sliced.slice_mass.sum() == pytest.approx(bat.mass, rel=1e-13)
    disc_inertia = bat.density * quad(bat.area_moment, 0.0, bat.length,
                                      points=list(bat.profile_z[1:-1]), epsabs=0, epsrel=1e-13)[0]
    assert sliced.slice_rotary_inertia.sum() == pytest.approx(disc_inertia, rel=1e-12)


def test_upper_face_sampling_mass_converges_at_first_order(taper):
    errors = [abs(bl.slice_bat(taper, n, sampling="upper-face").slice_mass.sum() / taper.mass - 1)
              for n in (50, 100, 200, 400)]
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    # a first-order error e(N) = c/N + d/N^2 halves per doubling but for d/(c N) ~ 1e-2 at N = 50
    np.testing.assert_allclose(ratios, 2.0, rtol=0.02)


def test_arrays_are_read_only_copies_and_replace_revalidates():
    z, radius = np.array([0.0, 0.5, 0.8]), np.array([0.02, 0.03, 0.03])
    bat = bl.Bat.from_profile(z, radius, **ASH)
    radius[0] = 1.0  # the caller's array is not the bat's
    assert bat.outer_radius[0] == 0.02
    with pytest.raises(ValueError, match="read-only"):
        bat.outer_radius[0] = 0.05
    stiffer = dataclasses.replace(bat, youngs_modulus=1.5e10)
    assert stiffer.mass == bat.mass and stiffer.youngs_modulus == 1.5e10
    with pytest.raises(ValueError, match=r"`youngs_modulus` must be positive"):
        dataclasses.replace(bat, youngs_modulus=-1.0)


@pytest.mark.parametrize("on_grid", [False, True])
def test_a_shape_profile_is_the_grid_and_the_corners_each_once(on_grid):
    """WoodBatShape.profile: every 2 mm point and every corner, strictly increasing; a corner that
    falls on a grid point (exactly, in floating point) is not repeated."""
    shape = bl.WoodBatShape()
    grid = np.linspace(0.0, shape.length, int(math.ceil(shape.length / 0.002)) + 1)
    ends = (grid[150], grid[280]) if on_grid else (grid[150] + 7e-4, grid[280] + 3e-4)
    shape = dataclasses.replace(shape, taper_start=float(ends[0]), taper_end=float(ends[1]))
    z, radius = shape.profile()
    corners = [shape.knob_length, shape.taper_start, shape.taper_end, shape.length - shape.end_length]
    np.testing.assert_array_equal(z, np.union1d(grid, corners))
    assert np.all(np.diff(z) > 0.0)
    assert np.isin([shape.taper_start, shape.taper_end], grid).all() == on_grid
    np.testing.assert_array_equal(radius, shape.radius(z))


def test_the_unchecked_constructor_of_batlabs_hot_paths_builds_the_same_bat():
    """Bat._of_checked_solid_profile (the designer's, for valid shapes) against Bat.from_profile:
    the same arrays, interpolants, mass properties and slices, exactly (the same arithmetic), and as
    immutable; dataclasses.replace of it still checks its argument."""
    z, radius = bl.WoodBatShape().profile()
    checked = bl.Bat.from_profile(z, radius, **ASH, name="shape")
    fast = bl.Bat._of_checked_solid_profile(z, radius, _pchip_coefficients(z, radius), **ASH,
                                            shear_coefficient=1.0, name="shape")
    for field in dataclasses.fields(bl.Bat):
        assert np.array_equal(getattr(fast, field.name), getattr(checked, field.name)), field.name
    assert np.array_equal(fast._outer.coefficients, checked._outer.coefficients)
    assert fast._inner.is_zero and not fast._inner.coefficients.any() and fast.length == checked.length
    at = np.linspace(0.0, checked.length, 97)
    assert np.array_equal(fast.radius(at), checked.radius(at))
    assert (fast.mass, fast.center_of_mass, fast.moment_of_inertia()) == (
        checked.mass, checked.center_of_mass, checked.moment_of_inertia())
    assert np.array_equal(bl.slice_bat(fast, 75).stiffness.toarray(),
                          bl.slice_bat(checked, 75).stiffness.toarray())
    with pytest.raises(ValueError, match="read-only"):
        fast.outer_radius[0] = 0.05
    with pytest.raises(ValueError, match=r"`youngs_modulus` must be positive"):
        dataclasses.replace(fast, youngs_modulus=-1.0)


# ----------------------------------------------------------------------------------------------------
def _profile(z=(0.0, 0.5, 0.8), radius=(0.02, 0.03, 0.03), **overrides):
    arguments = dict(ASH, **overrides)
    return bl.Bat.from_profile(list(z), list(radius), **arguments)


@pytest.mark.parametrize(("z", "radius", "inner", "message"), [
    ((0.0, 0.5, 0.5), (0.02,) * 3, None,
     r"`z` must be strictly increasing \(z\[k\+1\] > z\[k\]\); got z\[1\] = 0.5 m and z\[2\] = 0.5 m"),
    ((0.0, 0.6, 0.5), (0.02,) * 3, None, r"`z` must be strictly increasing .*z\[2\] = 0.5 m"),
    ((0.1, 0.5, 0.8), (0.02,) * 3, None, r"`z` must start at the knob, z\[0\] = 0 m; got z\[0\] = 0.1 m"),
    ((0.0, 0.5, 0.8), (0.02, -0.01, 0.02), None,
     r"`radius` must be positive \(radius > 0 m\); got -0.01 m at index 1"),
    ((0.0, 0.5, 0.8), (0.02, 0.0, 0.02), None, r"`radius` must be positive .*got 0 m at index 1"),
    ((0.0, 0.5, 0.8), (0.02, math.nan, 0.02), None, r"`radius` must hold finite numbers .*nan at index 1"),
    ((0.0, 0.5, 0.8), (0.02,) * 3, (0.01, 0.02, 0.01),
     r"`inner_radius` must be below the outer radius .*inner 0.02 m >= outer 0.02 m at index 1"),
    ((0.0, 0.5, 0.8), (0.02,) * 3, (0.01, -0.001, 0.01), r"`inner_radius` must be >= 0 m; got -0.001 m"),
    ((0.0, 0.5), (0.02,) * 3, None, r"`radius` and `inner_radius` must have the shape of `z`"),
])
def test_bad_profiles_are_rejected_with_a_clear_message(z, radius, inner, message):
    with pytest.raises(ValueError, match=message):
        bl.Bat.from_profile(list(z), list(radius), inner_radius=inner, **ASH)


@pytest.mark.parametrize("name", ["density", "youngs_modulus", "shear_modulus"])
@pytest.mark.parametrize("value", [0.0, -2.0, math.nan, math.inf])
def test_non_positive_or_non_finite_material_constants_are_rejected(name, value):
    shown = {0.0: "0", -2.0: "-2"}.get(value, "nan" if math.isnan(value) else "inf")
    with pytest.raises(ValueError, match=rf"`{name}` must be (positive|a finite number).*got {shown}"):
        _profile(**{name: value})


@pytest.mark.parametrize("kappa", [0.0, -0.1, 1.01])
def test_shear_coefficient_must_lie_in_zero_one(kappa):
    with pytest.raises(ValueError, match=r"`shear_coefficient` must satisfy 0 < shear_coefficient <= 1"):
        _profile(shear_coefficient=kappa)


def test_positions_off_the_bat_are_rejected(stand_in_bat):
    with pytest.raises(ValueError, match=r"`z` must lie on the bat \(0 <= z <= 0.864 m\); got 0.9 m"):
        stand_in_bat.radius(0.9)
    with pytest.raises(ValueError, match=r"`pivot` must lie on the bat .*got -0.1 m"):
        stand_in_bat.moment_of_inertia(-0.1)
