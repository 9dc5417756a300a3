"""Physics checks of batlab.design: hollow bats, the trampoline estimate, the objectives, the optimiser.

Oracles: closed forms for a uniform tube (mass, area moment, moment of inertia, Euler-Bernoulli
frequency with the hollow area moment), PCHIP's shift invariance (a constant wall stays constant), the
ring's frequency and compliance (Fourier series with sum 1/(n^2 - 1)^2 = pi^2/12 - 11/16), the point-
and line-load limits of a beam on an elastic foundation, scaling laws, the energy partition of two
springs in series, the rigid-bat closed form of Eq. (26), the Euler-Bernoulli node and the centre of
percussion of a uniform rod, and the rules and budget the optimiser must keep.

Tolerances: closed forms evaluated two ways differ by round-off, a few tens of ulps, so 1e-12; the
exact mass-property quadrature likewise (see test_geometry.py). Root finders and series are held to
their own stopping rule or truncation, grids to their step, stated at each check.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import batlab as bl
import batlab.design as design
from batlab.design import Budget

ALLOY = {"density": 2810.0, "youngs_modulus": 7.17e10, "shear_modulus": 2.69e10}  # 7075-T6
ASH = {"density": 700.0, "youngs_modulus": 1.2e10, "shear_modulus": 8.8e8}
EB_ROOT_1 = 4.7300407449  # first free-free Euler-Bernoulli root, beta L


@pytest.fixture(scope="module")
def paper_shape():
    """A WoodBatShape near the reconstructed paper bat (L = 0.864 m), independent of the fit."""
    return bl.WoodBatShape(handle_radius=0.0130, taper_start_radius=0.0143, taper_start=0.35,
                           taper_end=0.70, barrel_radius=0.0326)


@pytest.fixture(scope="module")
def budget(paper_shape):
    """The paper's mass; I within +-3 % of the start's."""
    unit = paper_shape.bat(density=1.0, youngs_modulus=1.2e10, shear_modulus=8.8e8)
    inertia = dataclasses.replace(unit, density=0.921 / unit.mass).moment_of_inertia()
    return Budget(mass=0.921, inertia_band=(0.97 * inertia, 1.03 * inertia))


def tube(length=0.8, radius=0.03, wall=0.002, **material):
    return design.hollow_bat([0.0, length], [radius, radius], wall, **(material or ALLOY))


# --------------------------------------------------------------------------------------------------
# Hollow bats
def test_uniform_tube_has_the_closed_form_mass_area_moment_and_inertia():
    length, radius, wall = 0.8, 0.03, 0.002
    bat = tube(length, radius, wall)
    inner = radius - wall
    mass = ALLOY["density"] * math.pi * (radius**2 - inner**2) * length
    area_moment = math.pi * (radius**4 - inner**4) / 4
    assert bat.mass == pytest.approx(mass, rel=1e-12)
    assert float(bat.area_moment(0.4)) == pytest.approx(area_moment, rel=1e-12)
    # I_cm = M L^2/12 + the discs' own rotary inertia rho (pi (R^4 - r^4)/4) L
    expected = mass * length**2 / 12 + ALLOY["density"] * area_moment * length
    assert bat.moment_of_inertia() == pytest.approx(expected, rel=1e-12)


def test_a_constant_wall_stays_constant_between_the_profile_points():
    z, outer = bl.aluminium_bat().profile_z, bl.aluminium_bat().outer_radius
    bat = design.hollow_bat(z, outer, 0.0026, **ALLOY)
    probe = np.random.default_rng(1).uniform(0.0, bat.length, 500)
    assert np.allclose(bat.radius(probe) - bat.hollow_radius(probe), 0.0026, rtol=0, atol=1e-15)


def test_the_shipped_alloy_bat_is_its_outer_profile_with_the_stated_wall():
    alloy = bl.aluminium_bat()
    rebuilt = design.hollow_bat(alloy.profile_z, alloy.outer_radius, bl.ALUMINIUM_WALL_THICKNESS,
                                **ALLOY)
    # the CSV rounds radii to 0.1 um: the 2.6 mm wall moves by up to 2e-7/2.6e-3 ~ 8e-5, mass with it
    # on average far less (the roundings of the two radii are independent): 1e-5 of the mass
    assert rebuilt.mass == pytest.approx(alloy.mass, rel=1e-5)
    f_rebuilt = bl.normal_modes(rebuilt, 75, 6).frequencies_hz[2:]
    f_alloy = bl.normal_modes(alloy, 75, 6).frequencies_hz[2:]
    assert f_rebuilt == pytest.approx(f_alloy, rel=1e-4)  # f ~ sqrt(I/A): half the wall's change


def test_slender_tube_bends_with_the_hollow_area_moment():
    """Euler-Bernoulli: omega_3 = (beta L)^2 sqrt(Y I/(rho A L^4)), I/A = (R^2 + r^2)/4."""
    length, radius, wall = 4.0, 0.01, 0.001
    bat = design.hollow_bat([0.0, length], [radius, radius], wall, density=2810.0,
                            youngs_modulus=7.17e10, shear_modulus=1e14)  # shear-stiff: EB limit
    inner = radius - wall
    exact = EB_ROOT_1**2 / (2 * math.pi) * math.sqrt(7.17e10 * (radius**2 + inner**2) / 4
                                                     / (2810.0 * length**4))
    errors = [bl.normal_modes(bat, n, 3, scheme="consistent").frequencies_hz[2] / exact - 1
              for n in (200, 400)]
    # what is left: rotary inertia (relative (beta r_g)^2 ~ 6e-5) and an O(N^-2) discretisation;
    # the area moment of a solid rod, R^2/4 instead of (R^2 + r^2)/4, would put f 26 % low
    assert np.all(np.abs(errors) < 1e-4)


@pytest.mark.parametrize("wall, message", [
    (0.03, "must be below the outer radius everywhere"),
    (0.05, "must be below the outer radius everywhere"),
    (0.0, "must be positive"),
    (-0.001, "must be positive"),
    (float("nan"), "must be positive"),
])
def test_a_wall_at_least_the_outer_radius_or_not_positive_is_refused(wall, message):
    with pytest.raises(ValueError, match=message):
        tube(wall=wall)


def test_a_wall_thicker_than_a_thin_handle_is_refused_where_it_happens():
    with pytest.raises(ValueError, match=r"0\.012 m >= 0\.011 m at z = 0\.2 m"):
        design.hollow_bat([0.0, 0.2, 0.8], [0.015, 0.011, 0.03], 0.012, **ALLOY)
    with pytest.raises(ValueError, match="one value or one per point"):
        design.hollow_bat([0.0, 0.8], [0.03, 0.03], [0.001, 0.002, 0.003], **ALLOY)


def test_wall_for_a_mass_matches_the_tube_formula_and_round_trips_on_the_alloy_bat():
    length, radius, mass = 0.8, 0.03, 0.8
    closed_form = radius - math.sqrt(radius**2 - mass / (2810.0 * math.pi * length))
    # Brent's xtol is 1e-12 m on a wall of ~1e-3 m: 1e-9 relative
    assert design.wall_thickness_for_mass([0.0, length], [radius, radius], mass, density=2810.0) == \
        pytest.approx(closed_form, rel=1e-9)
    alloy = bl.aluminium_bat()
    outer = alloy.profile_z, alloy.outer_radius
    exact_wall = design.hollow_bat(*outer, 0.0026, **ALLOY)
    assert design.wall_thickness_for_mass(*outer, exact_wall.mass, density=2810.0) == \
        pytest.approx(0.0026, rel=1e-9)


def test_a_mass_no_wall_can_reach_is_refused():
    with pytest.raises(ValueError, match="`mass` must be below"):
        design.wall_thickness_for_mass([0.0, 0.8], [0.03, 0.03], 10.0, density=2810.0)
    with pytest.raises(ValueError, match="`mass` must be positive"):
        design.wall_thickness_for_mass([0.0, 0.8], [0.03, 0.03], 0.0, density=2810.0)


# --------------------------------------------------------------------------------------------------
# The trampoline estimate
def test_ring_frequency_has_the_textbook_form_and_scalings():
    """omega_n = (h/a^2) sqrt(E/(12 rho (1 - nu^2))) n (n^2 - 1)/sqrt(n^2 + 1) for a thin ring."""
    a, h, nu = 0.032, 0.0026, 0.33
    textbook = [h / a**2 * math.sqrt(7.17e10 / (12 * 2810.0 * (1 - nu**2))) * n * (n**2 - 1)
                / math.sqrt(n**2 + 1) / (2 * math.pi) for n in (2, 3, 4)]
    computed = [design.hoop_frequency_hz(a + h / 2, h, density=2810.0, youngs_modulus=7.17e10,
                                         poisson_ratio=nu, n=n) for n in (2, 3, 4)]
    assert computed == pytest.approx(textbook, rel=1e-12)  # one formula two ways: round-off
    thicker = design.hoop_frequency_hz(a + h, 2 * h, density=2810.0, youngs_modulus=7.17e10)
    assert thicker / computed[0] == pytest.approx(2.0, rel=1e-12)  # f proportional to h at fixed a
    stiffer = design.hoop_frequency_hz(a + h / 2, h, density=2810.0, youngs_modulus=4 * 7.17e10)
    assert stiffer / computed[0] == pytest.approx(2.0, rel=1e-12)  # and to sqrt(E)


def test_axial_variation_raises_the_hoop_frequency_towards_the_ring_value_for_long_waves():
    ring = design.hoop_frequency_hz(0.0333, 0.0026, density=2810.0, youngs_modulus=7.17e10)
    lengths = [0.1, 0.3, 1.0, 10.0]
    shell = [design.hoop_frequency_hz(0.0333, 0.0026, density=2810.0, youngs_modulus=7.17e10,
                                      axial_half_wavelength=length) for length in lengths]
    assert all(f > ring for f in shell)
    assert np.all(np.diff(shell) < 0)
    # the shell's axial term falls as (a/length)^4: at the longest length it is below 1e-7 of the ring
    assert shell[-1] == pytest.approx(ring, rel=1e-6)


def test_the_lowest_hoop_mode_of_the_alloy_barrel_lies_in_the_measured_range():
    """Russell: the hoop modes of hollow bats lie at 1-2.5 kHz."""
    f = design.hoop_frequency_hz(bl.units.inches_to_m(2.625) / 2, 0.0026, density=2810.0,
                                 youngs_modulus=7.17e10)
    assert 1000.0 < f < 2500.0


def _foundation(n, a, h, e, nu):
    """(K, B) of harmonic n: the ring (or hoop) stiffness and the axial 'beam' stiffness."""
    d = e * h**3 / (12 * (1 - nu**2))
    if n == 0:
        return e * h / a**2, d
    return d * (n**2 - 1) ** 2 / a**4, e * h * a**2 / n**4


def test_barrel_compliance_tends_to_the_point_load_on_an_elastic_foundation():
    """Point load on a beam on an elastic foundation: w(0) = q beta/(2 K), beta = (K/(4 B))^(1/4)."""
    a, h, e, nu = 0.032, 0.0026, 7.17e10, 0.33
    shares = design.barrel_compliance(a + h / 2, h, youngs_modulus=e, poisson_ratio=nu,
                                      contact_half_width=1e-7, contact_half_length=1e-7, n_max=5,
                                      per_harmonic=True)
    expected = []
    for n in (0, 2, 3, 4, 5):
        stiffness, beam = _foundation(n, a, h, e, nu)
        beta = (stiffness / (4 * beam)) ** 0.25
        expected.append((0.5 if n == 0 else 1.0) / (math.pi * a) * beta / (2 * stiffness))
    # the point-load limit is approached as (contact size x beta)^2, which is ~1e-7 here
    assert shares == pytest.approx(expected, rel=1e-6)


def test_barrel_compliance_tends_to_the_ring_under_a_line_load():
    """A long line load: the ring, w = P a^3/(pi D l) sum_{n>=2} 1/(n^2 - 1)^2 (+ the hoop n = 0)."""
    a, h, e, nu = 0.032, 0.0026, 7.17e10, 0.33
    d = e * h**3 / (12 * (1 - nu**2))
    length = 2e4  # m: the 'patch' is a line along the axis
    compliance = design.barrel_compliance(a + h / 2, h, youngs_modulus=e, poisson_ratio=nu,
                                          contact_half_width=1e-7, contact_half_length=length / 2,
                                          n_max=3000)
    ring = a**3 / (math.pi * d * length) * (math.pi**2 / 12 - 11 / 16)
    breathing = a / (2 * math.pi * e * h * length)
    # the Fourier series truncated at n_max = 3000 misses sum_{n > 3000} 1/n^4 ~ 1e-11 of the ring
    # part; the line-load limit is approached as (a/length)^2 ~ 1e-6
    assert compliance == pytest.approx(ring + breathing, rel=1e-5)


def test_barrel_compliance_scales_as_one_over_e_and_falls_with_the_wall():
    base = design.barrel_compliance(0.0333, 0.0026, youngs_modulus=7.17e10)
    assert design.barrel_compliance(0.0333, 0.0026, youngs_modulus=2 * 7.17e10) == \
        pytest.approx(base / 2, rel=1e-12)
    walls = [0.0015, 0.002, 0.0026, 0.0035]
    compliances = [design.barrel_compliance(0.0333, w, youngs_modulus=7.17e10) for w in walls]
    assert np.all(np.diff(compliances) < 0)
    # a point load on the ovaling harmonic alone: C ~ K^(-3/4) B^(-1/4) ~ h^(-5/2) at fixed a
    point = dict(contact_half_width=1e-7, contact_half_length=1e-7, n_max=2, per_harmonic=True)
    ovaling = [design.barrel_compliance(0.032 + w / 2, w, youngs_modulus=7.17e10, **point)[1]
               for w in (0.002, 0.004)]
    assert ovaling[0] / ovaling[1] == pytest.approx(2**2.5, rel=1e-12)


def test_bad_shell_input_is_refused():
    with pytest.raises(ValueError, match="`contact_half_width` must be below half the circumference"):
        design.barrel_compliance(0.0333, 0.0026, youngs_modulus=7.17e10, contact_half_width=0.2)
    with pytest.raises(ValueError, match="`wall_thickness` must be below the outer radius"):
        design.barrel_compliance(0.0333, 0.04, youngs_modulus=7.17e10)
    with pytest.raises(ValueError, match="`n_max` must satisfy 2 <= n_max"):
        design.barrel_compliance(0.0333, 0.0026, youngs_modulus=7.17e10, n_max=1)
    with pytest.raises(ValueError, match="`poisson_ratio` must satisfy 0 <= poisson_ratio < 0.5"):
        design.hoop_frequency_hz(0.0333, 0.0026, density=2810.0, youngs_modulus=7.17e10,
                                 poisson_ratio=0.5)
    with pytest.raises(ValueError, match="`n` must satisfy 2 <= n"):
        design.hoop_frequency_hz(0.0333, 0.0026, density=2810.0, youngs_modulus=7.17e10, n=1)


def test_the_ball_spring_rebounds_in_the_contact_time():
    for tau in (0.6e-3, 1.5e-3):
        k = design.ball_stiffness(tau, 0.145)
        assert math.pi * math.sqrt(0.145 / k) == pytest.approx(tau, rel=1e-14)


def test_series_springs_share_the_energy_as_their_compliances():
    """e_eff^2 = (energy returned)/(energy stored) with F^2/(2k) in each spring."""
    force, k_ball, k_wall, e = 1.0, 4e6, 2.5e7, 0.456
    stored_ball, stored_wall = force**2 / (2 * k_ball), force**2 / (2 * k_wall)
    returned = e**2 * stored_ball + stored_wall
    assert design.trampoline_cor(e, k_ball / k_wall) == \
        pytest.approx(math.sqrt(returned / (stored_ball + stored_wall)), rel=1e-14)
    assert design.trampoline_cor(e, 0.0) == pytest.approx(e, rel=1e-15)
    assert design.trampoline_cor(1.0, 3.0) == pytest.approx(1.0, rel=1e-15)
    assert design.trampoline_cor(e, 1e12) == pytest.approx(1.0, rel=1e-9)  # 1 - O(1/ratio) = 1e-12
    ratios = np.geomspace(1e-3, 1e3, 20)
    assert np.all(np.diff([design.trampoline_cor(e, r) for r in ratios]) > 0)
    with pytest.raises(ValueError, match="`stiffness_ratio` must satisfy 0 <= stiffness_ratio"):
        design.trampoline_cor(e, -0.1)
    with pytest.raises(ValueError, match="`cor` must satisfy 0 < cor <= 1"):
        design.trampoline_cor(1.2, 0.1)


def test_trampoline_estimate_of_the_alloy_bat_is_consistent_with_its_parts():
    alloy = bl.aluminium_bat()
    swing = bl.Swing.section_viii()
    estimate = design.trampoline(alloy, 0.70, swing)
    assert estimate.wall_thickness == pytest.approx(0.0026, abs=2e-7)  # the CSV's 0.1 um, twice
    k_wall = 1 / design.barrel_compliance(estimate.radius, estimate.wall_thickness,
                                          youngs_modulus=alloy.youngs_modulus)
    assert estimate.wall_stiffness == pytest.approx(k_wall, rel=1e-12)
    ratio = design.ball_stiffness(swing.contact_time, swing.ball_mass) / k_wall
    assert estimate.effective_cor == pytest.approx(design.trampoline_cor(swing.cor, ratio), rel=1e-12)
    assert estimate.effective_contact_time == pytest.approx(swing.contact_time * math.sqrt(1 + ratio))
    assert estimate.swing.cor == estimate.effective_cor
    assert estimate.swing.contact_time == estimate.effective_contact_time
    assert estimate.wall_periods_per_contact == \
        pytest.approx(estimate.hoop_frequency_hz * estimate.effective_contact_time)


def test_a_solid_bat_has_no_trampoline():
    with pytest.raises(ValueError, match="must be hollow at `at` = 0.7 m"):
        design.trampoline(bl.van_zandt_bat(), 0.70)
    with pytest.raises(ValueError, match="impact point `at` must satisfy 0 <= at <= 0.8636"):
        design.trampoline(bl.aluminium_bat(), 0.95)


# --------------------------------------------------------------------------------------------------
# Swings about the hands
def test_a_swing_about_a_pivot_holds_the_pivot_still_and_moves_every_bat_alike():
    alloy, wood = bl.aluminium_bat(), bl.van_zandt_bat()
    for bat in (alloy, wood):
        swing = design.swing_about(bat, bl.Swing.paper(), 0.15)
        assert swing.bat_speed + swing.angular_speed * (0.15 - bat.center_of_mass) == \
            pytest.approx(0.0, abs=1e-12)
        assert swing.angular_speed == bl.Swing.paper().angular_speed
    z = 0.70
    speeds = [design.swing_about(bat, pivot=0.15) for bat in (alloy, wood)]
    at_z = [s.bat_speed + s.angular_speed * (z - bat.center_of_mass)
            for s, bat in zip(speeds, (alloy, wood))]
    assert at_z[0] == pytest.approx(at_z[1], rel=1e-12)
    with pytest.raises(ValueError, match=r"`pivot` must satisfy 0 <= pivot < 0\.595\d+ \(in m\); got 0\.7 m"):
        design.swing_about(wood, pivot=0.7)


# --------------------------------------------------------------------------------------------------
# The objectives
def test_a_flat_curve_is_within_any_band_over_its_whole_span():
    z = np.linspace(0.4, 0.83, 50)
    assert design.width_within(z, np.full_like(z, 37.0)) == pytest.approx(0.43, rel=1e-14)
    assert design.within_peak(z, np.full_like(z, 37.0)).tolist() == [[0.4, 0.83]]


def test_width_of_a_parabola_is_exact_to_second_order_in_the_grid_step():
    """v = 1 - ((z - z0)/s)^2 is within f of its peak for |z - z0| <= s sqrt(f).

    On a grid of step dz the sampled peak is low by at most v'' dz^2/8 and a linear crossing is off
    by at most v'' dz^2/(8 |v'|): together the width is off by at most dz^2/(2 s sqrt(f)).
    """
    z0, s, f = 0.68, 0.3, 0.02
    exact = 2 * s * math.sqrt(f)
    for n in (21, 41, 81, 161, 321):
        z = np.linspace(0.45, 0.85, n) + 1.3e-3  # the peak falls between grid points
        step = z[1] - z[0]
        error = abs(design.width_within(z, 40 * (1 - ((z - z0) / s) ** 2), f) - exact)
        assert error <= step**2 / (2 * s * math.sqrt(f))
    assert error < 1e-4 * exact


def test_two_humps_give_two_intervals_whose_lengths_add():
    z = np.linspace(0.0, 1.0, 2001)
    v = np.maximum(1 - ((z - 0.25) / 0.1) ** 2, 0.0) + np.maximum(1 - ((z - 0.75) / 0.1) ** 2, 0.0)
    intervals = design.within_peak(z, v, 0.04)
    assert intervals.shape == (2, 2)
    # symmetric humps on a symmetric grid: the midpoints are exact but for round-off
    assert intervals.mean(axis=1) == pytest.approx([0.25, 0.75], abs=1e-9)
    # the parabola rule above, dz^2/(2 s sqrt(f)) = 2.5e-7 per hump on 0.04: 1e-5 of the total
    assert design.width_within(z, v, 0.04) == pytest.approx(2 * 2 * 0.1 * 0.2, rel=1e-5)


@pytest.mark.parametrize("z, v, fraction, message", [
    ([0.5, 0.4, 0.6], [1, 2, 3], 0.02, "must be strictly increasing"),
    ([0.4, 0.5], [1, 2, 3], 0.02, "the same number"),
    ([0.4], [1.0], 0.02, "the same number"),
    ([0.4, 0.5], [-1.0, -2.0], 0.02, "must have a positive peak"),
    ([0.4, 0.5], [1.0, 2.0], 1.0, "`fraction` must satisfy 0 < fraction < 1"),
])
def test_bad_curves_are_refused(z, v, fraction, message):
    with pytest.raises(ValueError, match=message):
        design.width_within(z, v, fraction)


def test_rigid_sweet_spot_width_matches_the_closed_form_of_eq_26():
    bat = bl.van_zandt_bat()
    swing = bl.Swing.paper()
    at = np.linspace(0.55, 0.85, 3001)
    r = at - bat.center_of_mass
    mass, inertia = bat.mass, bat.moment_of_inertia()
    effective = mass * inertia / (inertia + mass * r**2)
    m, e = swing.ball_mass, swing.cor
    rigid = ((m - e * effective) * swing.pitch_speed
             + (1 + e) * effective * (swing.bat_speed + swing.angular_speed * r)) / (m + effective)
    fine = np.linspace(0.55, 0.85, 300001)
    r_fine = fine - bat.center_of_mass
    eff_fine = mass * inertia / (inertia + mass * r_fine**2)
    v_fine = ((m - e * eff_fine) * swing.pitch_speed
              + (1 + e) * eff_fine * (swing.bat_speed + swing.angular_speed * r_fine)) / (m + eff_fine)
    exact = np.ptp(fine[v_fine >= 0.98 * v_fine.max()])
    # the reference is good to its grid step, 1e-6 m; the width on the 1e-4 m grid to the parabola
    # rule above, dz^2/(2 s sqrt(f)) ~ 1e-7 m with s ~ 0.3 m: both far inside 2e-5 m
    assert design.width_within(at, rigid) == pytest.approx(exact, abs=2e-5)
    assert design.sweet_spot_width(bat, swing, model="rigid", at=at) == pytest.approx(exact, abs=2e-5)


def _euler_bernoulli_node(length: float) -> float:
    """The barrel-side node of the first free-free Euler-Bernoulli mode of a uniform rod, m."""
    b = EB_ROOT_1 / length
    sigma = (math.cosh(EB_ROOT_1) - math.cos(EB_ROOT_1)) / (math.sinh(EB_ROOT_1) - math.sin(EB_ROOT_1))

    def shape(x):
        return math.cosh(b * x) + math.cos(b * x) - sigma * (math.sinh(b * x) + math.sin(b * x))

    return brentq(shape, 0.6 * length, 0.9 * length)


def test_node_minus_cop_of_a_slender_uniform_rod_has_its_closed_form():
    length, radius, pivot = 0.864, 0.003, 0.10
    rod = bl.Bat.uniform(length=length, radius=radius, **ASH)
    z_cm = length / 2
    cop = z_cm + (length**2 / 12 + radius**2 / 4) / (z_cm - pivot)  # discs' rotary inertia included
    node = _euler_bernoulli_node(length)
    assert node / length == pytest.approx(0.7758, abs=1e-4)  # the textbook 0.7758 L, 4 digits
    modes = bl.normal_modes(rod, 400, 3, scheme="consistent")
    # N = 400 (dz = 2.2 mm): the discretisation and the linear interpolation of the node between
    # slice centres move it by O((beta dz)^2 dz) ~ 1e-6 m; shear and rotary inertia at
    # R/L = 3.5e-3 by ~(beta R)^2 L ~ 1e-5 m; brentq's xtol is 2e-12 m. 2e-4 m is a wide margin.
    assert design.node_cop_distance(rod, pivot=pivot, modes=modes) == \
        pytest.approx(node - cop, abs=2e-4)


# --------------------------------------------------------------------------------------------------
# The optimiser
@pytest.mark.parametrize("kwargs, message", [
    (dict(mass=0.0, inertia_band=(0.04, 0.045)), "`mass` must be positive"),
    (dict(mass=0.9, inertia_band=(0.045, 0.04)), r"`inertia_band` must satisfy 0 < low <= high"),
    (dict(mass=0.9, inertia_band=(-1.0, 0.04)), r"`inertia_band` must satisfy 0 < low <= high"),
    (dict(mass=0.9, inertia_band=0.04), r"`inertia_band` must be a pair"),
    (dict(mass=0.9, inertia_band=(0.04, 0.045), density_band=(800, 600)),
     "`density_band` must satisfy"),
    (dict(mass=0.9, inertia_band=(0.04, 0.045), max_length=1.2),
     r"`max_length` must satisfy 0 < max_length <= 1.0668"),
    (dict(mass=0.9, inertia_band=(0.04, 0.045), max_diameter=0.08), r"`max_diameter` must satisfy"),
])
def test_bad_budgets_are_refused(kwargs, message):
    with pytest.raises(ValueError, match=message):
        Budget(**kwargs)


def test_an_infeasible_design_scores_above_every_feasible_one(paper_shape, budget):
    feasible = design.evaluate_design(paper_shape, "width", budget=budget)
    assert feasible.feasible and feasible.violations == () and feasible.score == -feasible.value
    disordered = dataclasses.asdict(paper_shape) | {"taper_start": 0.50, "taper_end": 0.49}
    out_of_order = design.evaluate_design(disordered, "width", budget=budget)
    assert out_of_order.shape is None and "is broken" in out_of_order.violations[0]
    heavy = design.evaluate_design(dataclasses.replace(paper_shape, barrel_radius=0.0345), "width",
                                   budget=budget)
    for result in (out_of_order, heavy):
        assert not result.feasible and math.isnan(result.value)
        assert result.score >= 1.0 > feasible.score
    assert any("moment of inertia" in text for text in heavy.violations)


def test_an_evaluation_keeps_the_modes_its_objective_was_computed_from(paper_shape, budget):
    """The modes of a feasible evaluation are the fresh modes of its bat (the same solve); an
    infeasible design computes none."""
    for objective, count in (("width", 20), ("node-cop", 3)):
        result = design.evaluate_design(paper_shape, objective, budget=budget)
        fresh = bl.normal_modes(result.bat, 75, count)
        assert result.modes.n_modes == count and result.modes.bat is result.bat
        np.testing.assert_array_equal(result.modes.frequencies_hz, fresh.frequencies_hz)
        assert "modes" not in repr(result)  # a printed evaluation stays a few lines, not the arrays
    heavy = design.evaluate_design(dataclasses.replace(paper_shape, barrel_radius=0.0345), "width",
                                   budget=budget)
    assert not heavy.feasible and heavy.modes is None


def test_a_bottle_shaped_handle_breaks_a_monotone_budget(paper_shape, budget):
    bottle = dataclasses.replace(paper_shape, handle_radius=0.016, taper_start_radius=0.0143)
    result = design.evaluate_design(bottle, "node-cop", budget=budget)
    assert not result.feasible and any("handle radius" in text for text in result.violations)


def _assert_within_rules_and_budget(result, budget):
    bat = result.bat
    assert bat.mass == pytest.approx(budget.mass, rel=1e-12)
    assert bat.length <= budget.max_length
    assert 2 * np.max(bat.outer_radius) <= budget.max_diameter
    low, high = budget.inertia_band
    assert low <= bat.moment_of_inertia(budget.inertia_pivot) <= high
    assert budget.density_band[0] <= bat.density <= budget.density_band[1]
    assert result.shape.handle_radius <= result.shape.taper_start_radius <= result.shape.barrel_radius
    for name, (a, b) in result.bounds.items():
        assert a <= getattr(result.shape, name) <= b
    assert result.evaluations <= result.max_evaluations
    assert result.history.size == result.evaluations
    assert np.all(np.diff(result.history) >= 0 if result.objective == "width" else
                  np.diff(result.history) <= 0)


def test_the_widest_sweet_spot_design_keeps_the_budget_and_beats_the_start(paper_shape, budget):
    result = design.design_bat("width", start=paper_shape, budget=budget, max_evaluations=40)
    _assert_within_rules_and_budget(result, budget)
    assert result.value > result.start_value
    assert result.improvement == pytest.approx(result.value - result.start_value, rel=1e-12)
    check = design.sweet_spot_width(result.bat, design.swing_about(result.bat), )
    # the result's bat re-evaluated with fresh modes: the same computation, round-off only (the
    # result reports the search's own width, from modes refined from a neighbour's)
    assert result.sweet_spot_width == pytest.approx(check, rel=1e-12)
    assert result.value == pytest.approx(check, rel=1e-12)
    assert result.node == pytest.approx(bl.barrel_node(bl.normal_modes(result.bat, 75, 20), 3),
                                        rel=1e-12)


def test_warm_started_modes_of_an_optimisation_are_the_fresh_modes(paper_shape, budget, monkeypatch):
    """Inside design_bat each design's modes are refined from those of the nearest recent design.
    They must be the modes a fresh solve of the same sliced bat gives: frequencies within the round-off
    of two backward-stable solves, 2 eps ||A||_2 kappa_q per eigenvalue (||A||_2 <= the largest
    absolute row sum of the scaled matrix, kappa_q the eigenvalue's condition number from the fresh
    left and right vectors; tests/numerics.py), and the same shapes to the round-off of their
    vectors, 2 eps ||A|| kappa_q / gap_q each (first-order perturbation of an eigenvector; the
    refinement stops once a step could only move them by that), with MARGIN. A wrong or mixed mode
    would differ by O(1)."""
    import batlab.design.optimise as optimise
    from batlab import modes as solver
    from numerics import EPS, MARGIN, eigenvalue_condition, frequency_rtol, gershgorin_norm, \
        interleave, scaled_stiffness

    compared = []
    original = optimise._modes_near

    def checked(sliced, previous):
        warm = original(sliced, previous)
        if warm is not None:
            fresh = solver.modes_of(sliced, previous.n_modes)
            root = np.sqrt(sliced.mass_diagonal)[None, :]
            kappa = eigenvalue_condition((interleave(fresh.left_displacement, fresh.left_rotation)
                                          * root).T,
                                         (interleave(fresh.displacement, fresh.rotation) * root).T)
            error = 2 * EPS * gershgorin_norm(scaled_stiffness(sliced)) * kappa
            rtol = frequency_rtol(error, fresh.angular_frequencies**2)[2:]
            difference = np.abs(warm.frequencies_hz[2:] / fresh.frequencies_hz[2:] - 1)
            assert np.all(difference <= rtol), f"difference / tolerance {difference / rtol}"
            count = previous.n_modes
            values = np.sort((fresh.angular_frequencies**2)[:count])
            gaps = np.minimum(values[2:] - values[1:-1], np.r_[values[3:] - values[2:-1], np.inf])
            gaps[-1] = min(gaps[-1], float(np.sort(np.linalg.eigvals(scaled_stiffness(sliced)).real)[count])
                           - values[-1])  # the first mode not kept
            bound = 2 * MARGIN * EPS * gershgorin_norm(scaled_stiffness(sliced)) * kappa[2:] / gaps
            shapes = (np.abs(warm.displacement[2:] - fresh.displacement[2:]).max(axis=1)
                      / np.abs(fresh.displacement[2:]).max(axis=1))
            compared.append(((difference / rtol).max(), (shapes / bound).max()))
            assert np.all(shapes <= bound), f"mode shapes differ by {(shapes / bound).max():.2g} x bound"
        return warm

    monkeypatch.setattr(optimise, "_modes_near", checked)
    design.design_bat("width", start=paper_shape, budget=budget, max_evaluations=20)
    assert len(compared) >= 5  # the warm start was taken, and checked, for most designs


@pytest.mark.parametrize("method", ["nelder-mead", "powell", "differential-evolution"])
def test_every_method_brings_the_node_closer_to_the_cop_within_budget(paper_shape, budget, method):
    result = design.design_bat("node-cop", start=paper_shape, budget=budget, method=method,
                               free=("taper_start", "taper_end"), max_evaluations=30)
    _assert_within_rules_and_budget(result, budget)
    assert result.value < result.start_value
    assert result.value == pytest.approx(abs(result.node - result.center_of_percussion), abs=1e-12)


def test_differential_evolution_is_reproducible_with_its_seed(paper_shape, budget):
    runs = [design.design_bat("node-cop", start=paper_shape, budget=budget, free=("taper_end",
                              "barrel_radius"), method="differential-evolution", max_evaluations=20,
                              seed=7) for _ in range(2)]
    assert dataclasses.asdict(runs[0].shape) == dataclasses.asdict(runs[1].shape)
    assert runs[0].history.tolist() == runs[1].history.tolist()


def test_a_budget_on_the_swing_weight_is_kept(paper_shape):
    unit = paper_shape.bat(density=1.0, youngs_modulus=1.2e10, shear_modulus=8.8e8)
    swing_weight = unit.moment_of_inertia(0.1524) * 0.921 / unit.mass  # about 6 in, at 0.921 kg
    budget = Budget(mass=0.921, inertia_band=(0.98 * swing_weight, 1.02 * swing_weight),
                    inertia_pivot=0.1524)
    result = design.design_bat("node-cop", start=paper_shape, budget=budget, free=("taper_end",),
                               max_evaluations=10)
    _assert_within_rules_and_budget(result, budget)


@pytest.mark.parametrize("kwargs, error, message", [
    (dict(objective="longest"), ValueError, "`objective` must be one of 'width', 'node-cop'"),
    (dict(method="annealing"), ValueError, "`method` must be one of"),
    (dict(free=("barrel_colour",)), ValueError, "`free` must be one of"),
    (dict(free=()), ValueError, "`free` must name one or more distinct parameters"),
    (dict(bounds={"barrel_radius": (0.03, 0.036)}, free=("barrel_radius",)), ValueError,
     r"bounds of `barrel_radius` must stay within the rules \(barrel_radius <= 0.034925 m\)"),
    (dict(bounds={"length": (0.8, 1.1)}, free=("length",)), ValueError,
     r"bounds of `length` must stay within the rules \(length <= 1.0668 m\)"),
    (dict(bounds={"taper_end": (0.7, 0.6)}, free=("taper_end",)), ValueError,
     r"bounds of `taper_end` must satisfy 0 < low < high"),
    (dict(bounds={"taper_end": (0.40, 0.60)}, free=("taper_end",)), ValueError,
     r"bounds of `taper_end` must contain the start \(0.4 <= taper_end <= 0.6 m\); got 0.7 m"),
    (dict(bounds={"taper_start": (0.2, 0.4)}, free=("taper_end",)), ValueError,
     r"`bounds` must give \(low, high\) for the free parameter 'taper_end'"),
    (dict(max_evaluations=5), ValueError,
     "`max_evaluations` must be at least 12 for 'nelder-mead' with 5 free parameters; got 5"),
    (dict(max_evaluations=30, method="differential-evolution"), ValueError,
     "`max_evaluations` must be at least 50 for 'differential-evolution' with 5 free parameters"),
    (dict(max_evaluations=20.5), TypeError, "`max_evaluations` must be a whole number"),
    (dict(seed=-1), ValueError, "`seed` must satisfy 0 <= seed"),
])
def test_bad_optimiser_input_is_refused_with_a_clear_message(paper_shape, budget, kwargs, error, message):
    arguments = dict(objective="width", start=paper_shape, budget=budget) | kwargs
    with pytest.raises(error, match=message):
        design.design_bat(**arguments)


def test_a_start_outside_the_budget_is_refused(paper_shape):
    tight = Budget(mass=0.921, inertia_band=(0.050, 0.055))
    with pytest.raises(ValueError, match="`start` must satisfy the budget; it breaks: moment of inertia"):
        design.design_bat("width", start=paper_shape, budget=tight)


def test_results_are_frozen(paper_shape, budget):
    result = design.design_bat("node-cop", start=paper_shape, budget=budget, free=("taper_end",),
                               max_evaluations=4)
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.value = 0.0
    with pytest.raises(ValueError):
        result.history[0] = 1.0
    with pytest.raises(TypeError):
        result.bounds["taper_end"] = (0.5, 0.6)
    with pytest.raises(dataclasses.FrozenInstanceError):
        budget.mass = 1.0
