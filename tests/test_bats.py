"""The shipped bats, the profile reconstruction and the unit helpers."""

from __future__ import annotations

import dataclasses
import importlib.util
from pathlib import Path

import numpy as np
import pytest

import batlab as bl
from batlab import reconstruct
from numerics import MARGIN  # tests/numerics.py

ROOT = Path(__file__).resolve().parents[1]
SECTION_VIII = dict(youngs_modulus=1.62e10, shear_modulus=1.05e9)


def test_van_zandt_bat_meets_the_papers_length_mass_and_inertia():
    bat = bl.van_zandt_bat()
    assert bat.length == pytest.approx(0.864, rel=5e-3)
    assert bat.mass == pytest.approx(0.921, rel=5e-3)
    assert bat.moment_of_inertia() == pytest.approx(0.0433, rel=5e-3)
    assert (bat.youngs_modulus, bat.shear_modulus) == (1.20e10, 8.8e8)


def test_van_zandt_bat_matches_hansens_measured_frequencies_to_one_percent_rms():
    hansen = dataclasses.replace(bl.van_zandt_bat(), **SECTION_VIII)
    computed = bl.normal_modes(hansen, 75, 10, scheme="paper").frequencies_hz[2:]
    measured = np.array(bl.HANSEN_FREQUENCIES_HZ)
    rms = np.sqrt(np.mean((computed / measured - 1.0) ** 2))
    assert rms <= 0.01, f"RMS difference from Table II is {rms:.2%}"


def test_van_zandt_profile_is_a_plausible_wood_bat():
    bat = bl.van_zandt_bat()
    z = np.linspace(0.0, bat.length, 2001)
    radius = bat.radius(z)
    assert 2 * radius.max() <= bl.inches_to_m(2.75) + 1e-9  # the rules' largest diameter
    handle = radius[(z > 0.05) & (z < 0.30)]
    assert 0.018 < 2 * handle.min() < 0.032  # a handle of 0.7-1.25 in
    assert radius[0] > handle.min()  # a knob
    barrel = radius[(z > 0.70) & (z < 0.84)]
    assert barrel.min() > 0.9 * radius.max()
    assert radius[-1] < radius.max()  # a rounded end
    assert not bat.is_hollow
    assert 550.0 < bat.density < 800.0  # ash is about 600-700 kg/m^3


def test_no_profile_matches_both_tables_the_rayleigh_bound():
    """Y x 1.35 and S x 1.19 raise every frequency by between sqrt(1.19) and sqrt(1.35) (paper H too)."""
    bat = bl.van_zandt_bat()
    for scheme in ("consistent", "paper"):
        table_one = bl.normal_modes(bat, 75, 12, scheme=scheme).frequencies_hz[2:]
        table_two = bl.normal_modes(dataclasses.replace(bat, **SECTION_VIII), 75, 12,
                                    scheme=scheme).frequencies_hz[2:]
        ratio = table_two / table_one
        assert np.all(ratio >= np.sqrt(1.05e9 / 8.8e8) - 1e-9), ratio
        assert np.all(ratio <= np.sqrt(1.62e10 / 1.20e10) + 1e-9), ratio
    paper_ratio = np.array(bl.TABLE_II_THEORY_HZ[:4]) / np.array(bl.TABLE_I_FREQUENCIES_HZ[2:6])
    assert paper_ratio[0] > np.sqrt(1.35) + 0.05  # the paper's 1.254: impossible for one bat


def _make_profiles_module():
    spec = importlib.util.spec_from_file_location("make_profiles", ROOT / "tools" / "make_profiles.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_shipped_profiles_are_the_shapes_tabulated(tmp_path, monkeypatch):
    """Each CSV is its WoodBatShape constant written by tools/make_profiles.py, to the byte."""
    module = _make_profiles_module()
    monkeypatch.setattr(module, "DATA", tmp_path)
    module.main()
    for name in ("van_zandt_1992.csv", "maple_34in.csv", "aluminium_34in.csv"):
        assert (tmp_path / name).read_text() == (ROOT / "batlab" / "data" / name).read_text(), name
    z, outer, _ = bl.load_profile("van_zandt_1992.csv")
    # the CSV rounds radii to 1e-7 m: within half of that of the shape (and a few ulps)
    np.testing.assert_allclose(bl.VAN_ZANDT_SHAPE.radius(z), outer, rtol=0, atol=0.5e-7 + 1e-15)


def _van_zandt_problem():
    """The least-squares problem bl.reconstruct_van_zandt_bat() solves (batlab.reconstruct)."""
    y, s = bl.SECTION_VIII_MODULI
    return reconstruct._fit_problem(
        length=bl.PAPER_BAT["length"], mass=bl.PAPER_BAT["mass"],
        moment_of_inertia=bl.PAPER_BAT["moment_of_inertia"], frequencies_hz=bl.HANSEN_FREQUENCIES_HZ,
        modes=None, youngs_modulus=y, shear_modulus=s, fit_moduli=False, initial=None, hold=(),
        n_slices=75, scheme="paper", sampling="centre")


def _optimality_bound(problem, p, rounding):
    """Gradient g = J^T r of the fit's cost at p, the components free of an active bound, and the
    largest |g| a minimiser displaced by ``rounding`` (per parameter) can show.

    At a minimiser g = 0 in every direction no bound stops (KKT). A point displaced by delta from it
    has g = H delta with the Gauss-Newton Hessian H = J^T J, so |g| <= ||H||_2 ||delta||; and the
    Jacobian itself is good to ~sqrt(eps) relative (a forward difference of the profile with
    scipy's "2-point" step), which moves g by up to sqrt(eps) ||J||_2 ||r||.
    """
    residuals, jacobian = problem.residuals(p), problem.jacobian(p)
    gradient = jacobian.T @ residuals
    at_lower, at_upper = p <= 0.0, p >= problem.upper
    free = ~((at_lower & (gradient >= 0.0)) | (at_upper & (gradient <= 0.0)))
    hessian = jacobian.T @ jacobian
    bound = (np.linalg.norm(hessian, 2) * np.linalg.norm(rounding)
             + np.sqrt(np.finfo(float).eps) * np.linalg.norm(jacobian, 2) * np.linalg.norm(residuals))
    return gradient, free, hessian, MARGIN * bound


def test_the_shipped_shape_is_a_minimiser_of_the_reconstruction(van_zandt_refit):
    """VAN_ZANDT_SHAPE (so van_zandt_1992.csv) is where the reconstruction's least squares stops:
    its gradient vanishes to within what rounding its constants to 1e-9 m leaves, and a fresh refit
    (on this machine's BLAS) lands within the same optimality region, however ill-conditioned the
    problem is along taper_start (a weak direction: the refit may move 1e-8 m or more along it)."""
    problem, _, _ = _van_zandt_problem()
    stored = problem.parameters_of(bl.VAN_ZANDT_SHAPE)
    rounding = 0.5e-9 / problem.scale[problem.free]  # the constants keep 9 decimals of a metre
    gradient, free, hessian, bound = _optimality_bound(problem, stored, rounding)
    assert np.linalg.norm(gradient[free]) <= bound, (
        f"|gradient| {np.linalg.norm(gradient[free]):.3g} above the rounding's {bound:.3g}")
    # a fresh refit satisfies the same first-order condition, so the two differ by at most
    # H^-1 (2 bound) along the free directions: |H (p_refit - p_stored)| <= 2 bound
    refit = problem.parameters_of(van_zandt_refit.shape)
    step = hessian[np.ix_(free, free)] @ (refit - stored)[free]
    assert np.linalg.norm(step) <= 2 * bound, f"|H dp| = {np.linalg.norm(step):.3g}, bound {bound:.3g}"
    # and the check can fail: 100 roundings along the best-determined direction break it
    values, vectors = np.linalg.eigh(hessian[np.ix_(free, free)])
    moved = stored.copy()
    moved[free] += 100 * np.linalg.norm(rounding) * vectors[:, -1]
    moved_gradient, _, _, _ = _optimality_bound(problem, moved, rounding)
    assert np.linalg.norm(moved_gradient[free]) > bound


def test_profile_files_have_unit_bearing_headers():
    for name in ("van_zandt_1992.csv", "maple_34in.csv", "aluminium_34in.csv"):
        header = (ROOT / "batlab" / "data" / name).read_text().splitlines()[0]
        assert header == "z [m],outer radius [m],inner radius [m]"


@pytest.mark.slow
def test_fit_from_length_mass_and_inertia_alone_meets_them():
    fit = bl.fit_bat(length=0.864, mass=0.921, moment_of_inertia=0.0433)
    assert fit.bat.mass == pytest.approx(0.921, rel=1e-9)
    assert fit.bat.moment_of_inertia() == pytest.approx(0.0433, rel=1e-5)
    assert fit.frequencies_hz.size == 0 and fit.rms_error == 0.0


@pytest.mark.slow
def test_fitting_shape_and_moduli_together_recovers_known_moduli():
    """Frequencies made by a known bat: the joint fit must find its moduli again (no circularity)."""
    truth = bl.WoodBatShape(handle_radius=0.0125, taper_start=0.33, taper_end=0.62)
    bat = truth.bat(density=650.0, youngs_modulus=1.4e10, shear_modulus=9.5e8)
    target = bl.normal_modes(bat, 75, 10).frequencies_hz[2:]
    fit = bl.fit_bat(length=bat.length, mass=bat.mass, moment_of_inertia=bat.moment_of_inertia(),
                     frequencies_hz=target, fit_moduli=True, youngs_modulus=1.2e10,
                     shear_modulus=8.8e8)
    assert fit.rms_error < 2e-3
    # frequencies pin the moduli only together with the shape: they must land near the truth
    assert fit.bat.youngs_modulus == pytest.approx(1.4e10, rel=0.1)


@pytest.mark.slow
def test_holding_a_measured_diameter_makes_the_moduli_fit_well_posed():
    """With the barrel radius known, frequencies and L, M, I pin Y and S (no scale valley left)."""
    truth = bl.WoodBatShape(handle_radius=0.0125, taper_start=0.33, taper_end=0.62)
    bat = truth.bat(density=650.0, youngs_modulus=1.4e10, shear_modulus=9.5e8)
    target = bl.normal_modes(bat, 75, 10).frequencies_hz[2:]
    fit = bl.fit_bat(length=bat.length, mass=bat.mass, moment_of_inertia=bat.moment_of_inertia(),
                     frequencies_hz=target, fit_moduli=True, youngs_modulus=1.2e10,
                     shear_modulus=8.8e8, initial=bl.WoodBatShape(), hold=("barrel_radius",))
    assert fit.shape.barrel_radius == truth.barrel_radius
    assert fit.bat.youngs_modulus == pytest.approx(1.4e10, rel=1e-3)
    assert fit.bat.shear_modulus == pytest.approx(9.5e8, rel=1e-3)
    assert fit.bat.density == pytest.approx(650.0, rel=1e-3)


def test_fit_rejects_bad_requests():
    with pytest.raises(ValueError, match=r"`fit_moduli=True` needs at least 2 frequencies"):
        bl.fit_bat(length=0.864, mass=0.921, moment_of_inertia=0.0433, frequencies_hz=[170.0],
                   fit_moduli=True)
    with pytest.raises(ValueError, match=r"`frequencies_hz` must be positive"):
        bl.fit_bat(length=0.864, mass=0.921, moment_of_inertia=0.0433, frequencies_hz=[-1.0, 500.0])
    with pytest.raises(ValueError, match=r"`hold` may name only 'handle_radius', .*; got 'barrel'"):
        bl.fit_bat(length=0.864, mass=0.921, moment_of_inertia=0.0433, hold=("barrel",))
    with pytest.raises(ValueError, match=r"knob_length < taper_start < taper_end"):
        bl.WoodBatShape(taper_start=0.6, taper_end=0.5)


def test_other_shipped_bats():
    maple, alloy = bl.maple_bat(), bl.aluminium_bat()
    for bat in (maple, alloy):
        assert bl.m_to_inches(bat.length) == pytest.approx(34.0, abs=1e-6)
        assert 0.75 < bat.mass < 1.0  # 26-35 oz
        assert 2 * bat.radius(np.linspace(0, bat.length, 500)).max() <= bl.inches_to_m(2.75) + 1e-9
    wall = alloy.radius(0.5) - alloy.hollow_radius(0.5)
    assert wall == pytest.approx(bl.ALUMINIUM_WALL_THICKNESS, rel=1e-6)
    assert alloy.is_hollow and not maple.is_hollow
    # a stiff alloy tube rings far higher than wood (shell modes aside)
    f_alloy = bl.normal_modes(alloy, 75, 3).frequencies_hz[2]
    f_maple = bl.normal_modes(maple, 75, 3).frequencies_hz[2]
    assert f_alloy > 1.5 * f_maple


def test_bats_are_immutable():
    bat = bl.van_zandt_bat()
    with pytest.raises(dataclasses.FrozenInstanceError):
        bat.density = 1.0
    with pytest.raises(ValueError):
        bat.outer_radius[0] = 1.0


@pytest.mark.parametrize("forward, backward, value, expected", [
    (bl.inches_to_m, bl.m_to_inches, 1.0, 0.0254),
    (bl.feet_to_m, bl.m_to_feet, 1.0, 0.3048),
    (bl.ounces_to_kg, bl.kg_to_ounces, 16.0, 0.45359237),
    (bl.mph_to_mps, bl.mps_to_mph, 1.0, 0.44704),
])
def test_unit_conversions_are_exact_and_invert(forward, backward, value, expected):
    assert forward(value) == pytest.approx(expected, rel=1e-15)
    assert backward(forward(value)) == pytest.approx(value, rel=1e-15)


def test_the_fits_own_pchip_is_the_interpolant_a_bat_builds():
    """fit_bat and design_bat compute mass properties from their own PCHIP coefficients: they must
    be scipy's (the Bat's interpolant), the same arithmetic, so equal to round-off (a few ulps)."""
    from scipy.interpolate import PchipInterpolator

    from batlab.geometry import _pchip_coefficients

    rng = np.random.default_rng(7)
    profiles = [shape.profile() for shape in (bl.WoodBatShape(), bl.VAN_ZANDT_SHAPE, bl.MAPLE_SHAPE)]
    for size in (2, 3, 5, 9):  # random knots and radii, with flat runs and extrema
        z = np.concatenate([[0.0], np.cumsum(rng.uniform(0.05, 0.3, size - 1))])
        radius = rng.uniform(0.01, 0.03, size)
        radius[rng.integers(0, size)] = radius[0]
        profiles.append((z, radius))
    for z, radius in profiles:
        expected = PchipInterpolator(z, radius).c
        np.testing.assert_allclose(_pchip_coefficients(z, radius), expected, rtol=4e-16,
                                   atol=4e-16 * np.abs(expected).max())
