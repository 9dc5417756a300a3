"""Physics checks of batlab.impact: the ball's force, modal amplitudes and the sting (Eqs. 12-20).

Oracles: the sympy derivation of Eq. (20) and of the in-contact and damped closed forms (evaluated
in 40-digit arithmetic where double precision would cancel); direct quadrature of Eq. (19); a direct
time integration of the full equations of motion (all 2N modes); conservation of momentum, angular
momentum and energy; the work done by the ball; the impulsive limit tau -> 0 and its rate;
reciprocity; nodes of the consistent modes; left versus right vectors of the paper scheme; causality
of the complete modal sum.
"""

from __future__ import annotations

import math

import matplotlib
import mpmath
import numpy as np
import pytest
import scipy.integrate as integrate
import sympy as sp

import batlab as bl
from numerics import EPS, MARGIN, interleave  # tests/numerics.py
from batlab.impact import (arrival_time, breaking_point, elastic_admittance, half_sine_pulse,
                           impact, parabolic_pulse, spatial_weights)

TAU = 1.5e-3  # s, the paper's contact time
AT = 0.65  # m, the paper's impact point
INF = math.inf
WINDOW = np.linspace(0.0, 6e-3, 241)  # s


@pytest.fixture(scope="module")
def bat():
    return bl.van_zandt_bat()


@pytest.fixture(scope="module")
def paper_modes(bat):
    return bl.normal_modes(bat, 75, 20, scheme="paper")


@pytest.fixture(scope="module")
def consistent_modes(bat):
    return bl.normal_modes(bat, 75, 20, scheme="consistent")


@pytest.fixture(scope="module")
def small_complete(bat):
    """All 2N modes of a 24-slice consistent bat: the modal sum is then exact."""
    return bl.normal_modes(bat, 24, 48, scheme="consistent")


def unit_amplitudes(response, t):
    """A_q(t)/f_q: the response of each mode per unit modal impulse, shape (len(t), n_modes)."""
    return response.amplitudes(t) / response.modal_forces


def interleaved(response, t, elastic):
    """State (x, xdot) as interleaved [y0, phi0, ...] arrays, shape (len(t), 2N) each."""
    prefix = "elastic_" if elastic else ""
    y = getattr(response, prefix + "displacement")(t)
    phi = getattr(response, prefix + "rotation")(t)
    ydot = getattr(response, prefix + "velocity")(t)
    phidot = getattr(response, prefix + "rotation_rate")(t)
    x, v = np.empty(y.shape[:-1] + (2 * y.shape[-1],)), np.empty(y.shape[:-1] + (2 * y.shape[-1],))
    x[..., 0::2], x[..., 1::2], v[..., 0::2], v[..., 1::2] = y, phi, ydot, phidot
    return x, v


# ------------------------------------------------------------------ sympy: Eq. (20) and more
s_, t_, tau_, w_, r_ = sp.symbols("s t tau omega r", positive=True)
PARABOLA = 6 / tau_**3 * s_ * (tau_ - s_)  # Eq. (12) per unit impulse


@pytest.mark.slow
def test_eq20_is_the_duhamel_integral_after_contact():
    """Eq. (19) integrated over the contact gives the paper's Eq. (20), its leading minus too."""
    duhamel = sp.integrate(sp.sin(w_ * (t_ - s_)) * s_ * (tau_ - s_), (s_, 0, tau_)) / w_
    wt = w_ * tau_
    eq20 = -(1 / w_**4) * (sp.sin(w_ * t_) * (wt * sp.cos(wt) + wt - 2 * sp.sin(wt))
                           - sp.cos(w_ * t_) * (wt * sp.sin(wt) - 2 + 2 * sp.cos(wt)))
    assert sp.simplify(sp.expand_trig(duhamel - eq20)) == 0


def _damped_reference():
    """A(t)/f_q for the damped kernel exp(-r u) sin(omega_d u)/omega_d, during and after contact."""
    lam = sp.Symbol("lambda")
    kernel = sp.exp(lam * (t_ - s_))  # Im[.]/omega_d is the damped kernel for lam = -r + i omega_d
    during = sp.integrate(sp.expand(PARABOLA * kernel), (s_, 0, t_))
    after = sp.integrate(sp.expand(PARABOLA * kernel), (s_, 0, tau_))
    return (sp.lambdify((lam, t_, tau_), during, "mpmath"),
            sp.lambdify((lam, t_, tau_), after, "mpmath"))


def _reference_amplitude(during, after, lam, damped, t, tau):
    with mpmath.workdps(40):
        lam_mp, t_mp, tau_mp = mpmath.mpc(lam), mpmath.mpf(t), mpmath.mpf(tau)
        if t <= 0:
            return 0.0
        value = during(lam_mp, t_mp, tau_mp) if t < tau else after(lam_mp, t_mp, tau_mp)
        return float(mpmath.im(value) / damped)


@pytest.mark.parametrize("q_factor", [INF, 10.0, 0.8])
def test_closed_forms_match_the_sympy_derivation(paper_modes, q_factor):
    """Undamped and modal-damped A_q(t), during and after contact, at tau = 1.5 ms and at tiny tau.

    At tau = 1e-7 s, omega tau ~ 1e-4 for mode 3: a naive closed form loses everything to
    cancellation; the reference is evaluated in 40 digits.
    """
    during, after = _damped_reference()
    worst = 0.0
    for tau in (TAU, 1e-5, 1e-7):
        response = impact(paper_modes, AT, contact_time=tau, q_factor=q_factor)
        times = tau * np.array([-0.3, 1e-3, 0.2, 0.5, 0.9, 0.999, 1.0, 1.5, 7.0, 400.0])
        computed = unit_amplitudes(response, times)
        for q in (2, 3, 7, 12, 19):
            omega, rate = response.angular_frequencies[q], response.decay_rates[q]
            damped = math.sqrt(omega**2 - rate**2)
            reference = [_reference_amplitude(during, after, complex(-rate, damped), damped, t, tau)
                         for t in times]
            scale = np.max(np.abs(reference))
            worst = max(worst, float(np.max(np.abs(computed[:, q] - reference)) / scale))
    # The package switches to series where omega tau or r tau is small, so no form loses more than
    # the rounding of a dozen terms and of exp/sin at phases up to omega t ~ 1e4 rad (t = 400 tau):
    # the phase itself carries eps omega t ~ 2e-12 of the amplitude there. 1e-11 covers both.
    assert worst < 1e-11, f"largest relative error {worst:.2e}"


# ----------------------------------------------------------------- Eq. (19) by quadrature
@pytest.mark.parametrize("damping", ["modal", "envelope"])
@pytest.mark.parametrize("q_factor", [INF, 10.0])
@pytest.mark.parametrize("decay_rate", ["omega/2Q", "omega/Q"])
def test_closed_form_matches_quadrature_of_eq19(paper_modes, damping, q_factor, decay_rate):
    response = impact(paper_modes, AT, q_factor=q_factor, damping=damping, decay_rate=decay_rate)
    times = np.array([-1e-4, 0.0, 0.3e-3, 1.0e-3, TAU, 2.0e-3, 5.0e-3])
    computed = unit_amplitudes(response, times)
    computed_rate = response.amplitude_rates(times) / response.modal_forces
    for q in (0, 1, 2, 5, 12, 19):
        omega, rate = response.angular_frequencies[q], response.decay_rates[q]
        for k, t in enumerate(times):
            upper = min(max(t, 0.0), TAU)
            if omega == 0.0:  # rigid: A = int (t - s) g(s) ds, A' = int g(s) ds
                kernel, kernel_rate = (lambda s: t - s), (lambda s: 1.0)
            elif damping == "modal":
                wd = math.sqrt(omega**2 - rate**2)
                kernel = lambda s: (  # noqa: E731
                    math.exp(-rate * (t - s)) * math.sin(wd * (t - s)) / wd)
                kernel_rate = lambda s: math.exp(-rate * (t - s)) * (  # noqa: E731
                    math.cos(wd * (t - s)) - rate * math.sin(wd * (t - s)) / wd)
            else:
                kernel = lambda s: (  # noqa: E731
                    math.exp(-rate * t) * math.sin(omega * (t - s)) / omega)
                kernel_rate = lambda s: math.exp(-rate * t) * (  # noqa: E731
                    math.cos(omega * (t - s)) - rate * math.sin(omega * (t - s)) / omega)
            force = lambda s: 6.0 / TAU**3 * s * (TAU - s)  # noqa: E731
            # QUADPACK's own error estimate bounds the reference (asked for 1e-12, or round-off
            # near a zero of the integral); the closed form adds 1e-11 (the sympy test above)
            scale = 1.0 / omega if omega else 1e-3  # amplitude per unit impulse, s
            value, error = integrate.quad(lambda s: kernel(s) * force(s), 0.0, upper,
                                          epsabs=1e-14 * scale, epsrel=1e-12, limit=200)
            value_rate, error_rate = integrate.quad(lambda s: kernel_rate(s) * force(s), 0.0, upper,
                                                    epsabs=1e-14, epsrel=1e-12, limit=200)
            assert abs(computed[k, q] - value) <= MARGIN * error + 1e-11 * scale, (q, t)
            assert abs(computed_rate[k, q] - value_rate) <= MARGIN * error_rate + 1e-11, (q, t)


# ------------------------------------------------- modal sum vs the full equations of motion
def _time_integration(modes, response, damping_matrix):
    """Integrate M x'' + C x' + K x = f(t) piecewise over [0, tau] and [tau, 6 ms] (DOP853)."""
    sliced = modes.sliced
    mass = sliced.mass_diagonal
    stiffness = sliced.stiffness.toarray()
    size = mass.size
    force_shape = np.zeros(size)
    force_shape[0::2] = response.weights * response.impulse

    def rhs(t, state):
        x, v = state[:size], state[size:]
        force = force_shape * float(parabolic_pulse(t, response.contact_time))
        return np.concatenate([v, (force - stiffness @ x - damping_matrix @ v) / mass])

    state = np.zeros(2 * size)
    pieces = [WINDOW[WINDOW <= response.contact_time], WINDOW[WINDOW >= response.contact_time]]
    bounds = [(0.0, response.contact_time), (response.contact_time, WINDOW[-1])]
    solutions = []
    for (start, stop), t_eval in zip(bounds, pieces):
        solution = integrate.solve_ivp(rhs, (start, stop), state, method="DOP853", t_eval=t_eval,
                                       rtol=1e-11, atol=1e-16)
        assert solution.success
        solutions.append(solution.y[:size:2].T)
        state = solution.y[:, -1]
    return np.vstack([solutions[0], solutions[1][1:]])


@pytest.mark.parametrize("q_factor", [INF, 10.0])
def test_all_modes_reproduce_a_direct_time_integration(small_complete, q_factor):
    """With every one of the 2N modes the modal sum IS the solution: agree to 1e-6 of the peak."""
    response = impact(small_complete, AT, q_factor=q_factor, impulse=-1.0)
    mass = small_complete.sliced.mass_diagonal
    shapes = np.empty((small_complete.n_modes, mass.size))
    shapes[:, 0::2], shapes[:, 1::2] = small_complete.displacement, small_complete.rotation
    rates = response.decay_rates  # C = M Psi diag(2 r) Psi^T M: modal damping
    damping_matrix = (mass[:, None] * shapes.T) @ np.diag(2.0 * rates) @ (shapes * mass[None, :])
    direct = _time_integration(small_complete, response, damping_matrix)
    modal = response.displacement(WINDOW)
    error = np.max(np.abs(modal - direct)) / np.max(np.abs(direct))
    # DOP853 keeps each step's local error below rtol = 1e-11 of the state; the highest of the 48
    # modes (~60 kHz) sets ~1e4 steps over 6 ms, so the global error stays below ~1e4 rtol = 1e-7 of
    # the peak even if every local error added up. 1e-6 leaves a margin of 10.
    assert error < 1e-6, f"modal sum differs from the time integration by {error:.2e} of the peak"


# ------------------------------------------------------------------------- conservation laws
@pytest.mark.parametrize("scheme", ["paper", "consistent"])
@pytest.mark.parametrize("q_factor", [INF, 10.0])
def test_momentum_and_angular_momentum_after_contact(paper_modes, consistent_modes, scheme,
                                                     q_factor):
    modes = paper_modes if scheme == "paper" else consistent_modes
    sliced = modes.sliced
    response = impact(modes, AT, impulse=-3.0, q_factor=q_factor)
    times = np.linspace(TAU, 6e-3, 50)
    mass, inertia, z = sliced.slice_mass, sliced.slice_rotary_inertia, sliced.z
    z_cm = np.sum(mass * z) / np.sum(mass)
    z_hit = np.sum(response.weights * z)  # the force-weighted mean position
    momentum = response.velocity(times) @ mass
    angular = response.velocity(times) @ (mass * (z - z_cm)) - response.rotation_rate(times) @ inertia
    # The rigid modes carry all the momentum; each elastic mode adds t^T M Psi_q times its velocity.
    # The package projects the rigid modes out of the elastic vectors, so t^T M Psi_q is a sum of
    # 2N = 150 rounded products (~150 eps of |Psi_q|), and the elastic velocities are at most
    # ~1e3 times the rigid one at the impact point: 150 x 1e3 x eps ~ 3e-11, inside 1e-9.
    assert np.allclose(momentum, -3.0, rtol=1e-9, atol=0.0)
    assert np.allclose(angular, -3.0 * (z_hit - z_cm), rtol=1e-9, atol=0.0)


def _energy(modes, response, t, elastic=True):
    x, v = interleaved(response, t, elastic)
    mass, stiffness = modes.sliced.mass_diagonal, modes.sliced.stiffness
    return 0.5 * np.einsum("ti,i,ti->t", v, mass, v) + 0.5 * np.einsum("ti,ti->t", x,
                                                                        (stiffness @ x.T).T)


def energy_rounding(modes, response, t, elastic=True):
    """A bound on the rounding of ``_energy`` itself, J: gamma_n (|x|^T |K| |x| + v^T M v)/2 with
    gamma_n = n eps/(1 - n eps) for sums of n = 2N + 6 terms (Higham, Accuracy and Stability of
    Numerical Algorithms, 2nd ed., Sec. 3.1). K's entries reach lambda_max m while the energy is
    ~lambda_3 m x^2, so xKx loses ~eps lambda_max/lambda_3 ~ 1e-10 of itself: this, not the
    physics, is the floor of any energy check."""
    x, v = interleaved(response, t, elastic)
    mass, stiffness = modes.sliced.mass_diagonal, abs(modes.sliced.stiffness)
    n = x.shape[-1] + 6
    gamma = n * EPS / (1 - n * EPS)
    return 0.5 * gamma * (np.einsum("ti,ti->t", np.abs(x), (stiffness @ np.abs(x).T).T)
                          + np.einsum("ti,i,ti->t", v, mass, v))


def orthogonality_defect(modes):
    """max |Psi_p^T M Psi_q - delta_pq| of these modes: what round-off left of their orthogonality
    (tests/numerics.py bounds it; test_modes.py checks the bound)."""
    psi = interleave(modes.displacement, modes.rotation)
    gram = psi @ (modes.sliced.mass_diagonal[:, None] * psi.T)
    return float(np.abs(gram - np.eye(modes.n_modes)).max())


def test_energy_constant_after_contact_without_damping(consistent_modes):
    response = impact(consistent_modes, AT, q_factor=INF)
    times = np.linspace(TAU, 6e-3, 200)
    energy = _energy(consistent_modes, response, times)
    # In modal coordinates E = 1/2 sum_pq G_pq (a_p' a_q' + omega_p omega_q a_p a_q): the undamped
    # diagonal terms are constant, the cross terms oscillate. |cross| <= defect (sum_q |a_q'|)^2 / 2
    # <= defect n E (Cauchy-Schwarz), so ptp(E) <= 2 n defect E; and each energy is rounded.
    physics = 2 * consistent_modes.n_modes * orthogonality_defect(consistent_modes) * energy[0]
    rounding = 2 * energy_rounding(consistent_modes, response, times).max()
    bound = MARGIN * (physics + rounding)
    assert np.ptp(energy) <= bound, f"ptp {np.ptp(energy):.3g} J, bound {bound:.3g} J"
    assert bound < 1e-6 * energy[0], "the bound must stay far below any physical energy change"


def test_energy_only_decreases_with_modal_damping(consistent_modes):
    response = impact(consistent_modes, AT, q_factor=10.0)
    energy = _energy(consistent_modes, response, np.linspace(TAU, 6e-3, 2000))
    assert np.all(np.diff(energy) < 0.0)
    assert energy[-1] < 0.5 * energy[0]


def test_envelope_damping_energy_falls_overall(consistent_modes):
    """The paper's envelope is not a damped ODE: its energy may rise briefly (by < 2r/omega)."""
    response = impact(consistent_modes, AT, q_factor=10.0, damping="envelope")
    energy = _energy(consistent_modes, response, np.linspace(TAU, 6e-3, 2000))
    assert energy.max() <= energy[0] * (1.0 + 2.0 / 10.0)
    assert energy[-1] < 0.5 * energy[0]


def test_work_done_by_the_ball_is_the_energy_after_contact(consistent_modes):
    """int_0^tau F sum_i w_i ydot_i dt = kinetic + elastic energy after contact (rigid included)."""
    response = impact(consistent_modes, AT, q_factor=INF, impulse=-2.0)

    def power(t):
        return float(response.contact_force(t) * (response.velocity(t) @ response.weights))

    work, error = integrate.quad(power, 0.0, TAU, epsabs=0.0, epsrel=1e-12, limit=200)
    times = np.array([TAU, 4e-3])
    energy = _energy(consistent_modes, response, times, elastic=False)
    # quad's error estimate, the energy's cross terms and its rounding, as in the test above
    physics = 2 * consistent_modes.n_modes * orthogonality_defect(consistent_modes) * work
    rounding = energy_rounding(consistent_modes, response, times, elastic=False)
    assert np.all(np.abs(energy - work) <= MARGIN * (error + physics + rounding)), energy - work


# ---------------------------------------------------------------------------- limits
def test_short_contact_tends_to_an_impulse_at_the_expected_rates(paper_modes):
    """tau -> 0: A_q -> f_q sin(omega t)/omega, error O(tau); delayed by tau/2, error O(tau^2)."""
    times = np.linspace(0.2e-3, 6e-3, 200)
    omega = paper_modes.angular_frequencies[2:]
    plain, delayed = [], []
    taus = np.array([1e-5, 5e-6, 2.5e-6])  # omega_20 tau/2 < 0.35
    for tau in taus:
        response = impact(paper_modes, AT, contact_time=tau, q_factor=INF)
        unit = unit_amplitudes(response, times)[:, 2:]
        plain.append(np.max(np.abs(unit - np.sin(omega * times[:, None]) / omega) * omega))
        shifted = np.sin(omega * (times[:, None] - tau / 2)) / omega
        delayed.append(np.max(np.abs(unit - shifted) * omega))
    plain_rate = np.log2(plain[0] / plain[1]), np.log2(plain[1] / plain[2])
    delayed_rate = np.log2(delayed[0] / delayed[1]), np.log2(delayed[1] / delayed[2])
    # the next terms are O(tau^2) and O(tau^3): they bend the measured rates by ~omega_20 tau ~ 0.1 at
    # most over these taus, and by ~0.02 in practice at omega_20 tau/2 < 0.35; 0.05 separates 1 from 2
    assert np.allclose(plain_rate, 1.0, atol=0.05), plain_rate
    assert np.allclose(delayed_rate, 2.0, atol=0.05), delayed_rate


def test_rigid_modes_move_the_free_bat_as_a_rigid_body(paper_modes, bat):
    """After contact the centre of mass moves at p0/M (the discrete bat's mass) from t = tau/2."""
    response = impact(paper_modes, AT, impulse=-1.0, q_factor=INF)
    mass = paper_modes.sliced.slice_mass
    z = paper_modes.z
    times = np.array([TAU, 3e-3, 6e-3])
    centre = (response.displacement(times) @ mass) / mass.sum()
    # elastic modes add t^T M Psi_q a_q ~ 150 eps |a_q| (see the momentum test): ~1e-12 at most
    assert np.allclose(centre, -1.0 / mass.sum() * (times - TAU / 2), rtol=1e-11, atol=0.0)
    during = np.linspace(0.0, TAU, 7)
    centre_rate = (response.velocity(during) @ mass) / mass.sum()
    # the pulse is a quadratic, which quad's 21-point Gauss-Kronrod rule integrates exactly
    impulse_so_far = np.array([integrate.quad(lambda s: parabolic_pulse(s, TAU), 0, t)[0]
                               for t in during])
    # velocities ~1/M ~ 1 m/s per N s: 1e-11 as for the centre above
    assert np.allclose(centre_rate, -impulse_so_far / mass.sum(), rtol=0.0, atol=1e-11)
    assert abs(np.sum(mass * z) / mass.sum() - bat.center_of_mass) < 1e-3


def test_undamped_modal_and_envelope_agree_and_decay_rates_differ_by_two(paper_modes):
    times = np.linspace(0.0, 6e-3, 50)
    modal = impact(paper_modes, AT, q_factor=INF).amplitudes(times)
    envelope = impact(paper_modes, AT, q_factor=INF, damping="envelope").amplitudes(times)
    assert np.array_equal(modal, envelope)
    undamped = impact(paper_modes, AT, q_factor=INF, damping="envelope").amplitudes(times)[:, 2:]
    for reading, factor in (("omega/2Q", 0.5), ("omega/Q", 1.0)):
        damped = impact(paper_modes, AT, q_factor=10.0, damping="envelope",
                        decay_rate=reading).amplitudes(times)[:, 2:]
        omega = paper_modes.angular_frequencies[2:]
        # the same product in another order: a few ulps
        assert np.allclose(damped, undamped * np.exp(-factor * omega * times[:, None] / 10.0),
                           rtol=1e-13, atol=0.0)


# ----------------------------------------------------------- pulses, nodes and reciprocity
def test_pulses_have_unit_impulse_and_the_quadrature_path_agrees(paper_modes):
    for pulse in (parabolic_pulse, half_sine_pulse):
        total, error = integrate.quad(lambda s: float(pulse(s, TAU)), 0.0, TAU, epsabs=0.0,
                                      epsrel=1e-13)
        assert abs(total - 1.0) <= MARGIN * error + 1e-13
    times = np.linspace(-1e-4, 6e-3, 97)
    for name, function in (("parabolic", parabolic_pulse), ("half-sine", half_sine_pulse)):
        closed = impact(paper_modes, AT, pulse=name).displacement(times)
        by_quadrature = impact(paper_modes, AT, pulse=lambda t, tau: function(t, tau))
        numeric = by_quadrature.displacement(times)
        # the package's rule is 8-point Gauss-Legendre on panels of at most 2 rad of the fastest
        # kernel: its remainder, (n!)^4 phi^(2n+1) / ((2n+1) ((2n)!)^3) ~ 1e-18 per panel, is
        # nothing; what is left is the rounding of sums over ~1e3 nodes and 20 modes, < 1e-12
        assert np.max(np.abs(closed - numeric)) < 1e-11 * np.max(np.abs(closed)), name


def test_half_sine_in_resonance_with_a_mode_stays_finite(paper_modes):
    """pi/tau equal to omega_3: the closed form's two exponentials coincide; the series takes over."""
    tau = math.pi / paper_modes.angular_frequencies[2]
    response = impact(paper_modes, AT, contact_time=tau, pulse="half-sine", q_factor=INF)
    by_quadrature = impact(paper_modes, AT, contact_time=tau, q_factor=INF,
                           pulse=lambda t, d: half_sine_pulse(t, d))
    times = np.linspace(0.0, 3 * tau, 61)
    # as above: the quadrature is exact to round-off, and so must the resonant series be
    assert np.allclose(response.amplitudes(times), by_quadrature.amplitudes(times), rtol=0,
                       atol=1e-11 * np.abs(response.amplitudes(times)).max())


def test_point_force_at_a_node_leaves_that_mode_unexcited(consistent_modes):
    for mode in (3, 4, 5):
        for node in consistent_modes.nodes(mode):
            response = impact(consistent_modes, float(node), spread="point")
            forces = np.abs(response.modal_forces)
            # nodes and point weights interpolate the same straight line between two slices: the
            # force vanishes but for the rounding of the node (eps z) times the shape's slope
            assert forces[mode - 1] < 1e-13 * forces.max(), (mode, node)


def test_paper_scheme_drives_modes_through_left_vectors(paper_modes):
    """At the right vector's node of mode 3 the paper scheme still excites mode 3 (its left vector
    does not vanish there); at the left vector's zero it does not."""
    right_node = float(paper_modes.nodes(3)[-1])
    typical = np.abs(impact(paper_modes, AT, spread="point").modal_forces[2])
    at_right_node = abs(impact(paper_modes, right_node, spread="point").modal_forces[2])
    assert at_right_node > 1e-3 * typical
    left = paper_modes.left_displacement[2]
    z = paper_modes.z
    k = np.flatnonzero(np.sign(left[:-1]) * np.sign(left[1:]) < 0)[-1]
    left_node = z[k] + (z[k + 1] - z[k]) * left[k] / (left[k] - left[k + 1])
    at_left_node = abs(impact(paper_modes, float(left_node), spread="point").modal_forces[2])
    assert at_left_node < 1e-13 * typical  # the rounding of the node, as in the test above
    assert abs(left_node - right_node) > 1e-4


@pytest.mark.parametrize("spread", ["point", "five-slice"])
def test_reciprocity(consistent_modes, spread):
    """Response at a to a hit at b equals response at b to a hit at a (symmetric scheme)."""
    times = np.linspace(0.0, 6e-3, 61)
    a, b = 0.31, 0.72
    at_a = impact(consistent_modes, b, spread=spread).displacement(times) @ \
        spatial_weights(consistent_modes.z, a, spread=spread)
    at_b = impact(consistent_modes, a, spread=spread).displacement(times) @ \
        spatial_weights(consistent_modes.z, b, spread=spread)
    # W = Psi for this scheme, so the two sums hold the same products in another order: a few ulps of
    # each of 20 modes' terms, which cancel to ~1e-2 of the largest term, so ~20 x 100 eps ~ 5e-13
    assert np.max(np.abs(at_a - at_b)) < 1e-12 * np.max(np.abs(at_a))


def test_phi_functions_match_their_definition_in_high_precision():
    """phi_k(x) = (e^x - sum_{j<k} x^j/j!)/x^k (mpmath, 80 digits: at |x| = 1e-9 the difference
    cancels 9 k digits) inside and outside the series'
    radius. Bounds, absolute: the series (|x| < 2) sums 27 terms c_n x^n, each with at most ~n + 2
    roundings (the powers by repeated products), so errs by <= 30 eps sum |c_n x^n| = 30 eps
    phi_k(|x|); the recurrence adds about 4 eps (|phi_j| + 1/j!) <= 8 eps a step and divides earlier
    errors by |x| >= 2, so errs by <= 8 (k + 1) eps (|phi_j(x)| <= 1/j! for Re x <= 0)."""
    from batlab.impact import _phi

    def exact(k, x):
        with mpmath.workdps(80):
            x = mpmath.mpc(x)
            if x == 0:
                return complex(1 / mpmath.factorial(k))
            return complex((mpmath.exp(x) - sum(x**j / mpmath.factorial(j) for j in range(k))) / x**k)

    points = [0.0, -1e-9 + 1e-9j, -0.5, 1.5j, -1.2 + 1.5j, -1.999, 1.9999j, -2.0, 2.0j, -0.3 + 2.5j,
              -7.0 + 40.0j, -150.0 + 900.0j]
    for k in range(5):
        values = _phi(k, np.array(points))
        for x, value in zip(points, values):
            size = abs(x)
            bound = 30 * EPS * exact(k, size).real if size < 2 else 8 * (k + 1) * EPS
            assert abs(value - exact(k, x)) <= bound, (k, x)


def test_the_phi_functions_computed_together_are_each_computed_alone():
    """impact._phis shares the exponential and the recurrence between orders: each order must be
    _phi's to the last bit, inside and outside the series' radius (|x| < 2) and on its edge."""
    from batlab.impact import _phi, _phis
    x = np.concatenate([np.linspace(-3.0, 0.0, 13) + 1j * np.linspace(0.0, 40.0, 13),
                        [2.0j, -2.0 + 0j, -1e-9 + 1e-9j, 0j, -150.0 + 900.0j]])
    for low, high in ((0, 3), (2, 3), (1, 1)):
        together = _phis(low, high, x.reshape(3, 6))
        for order, values in zip(range(low, high + 1), together):
            np.testing.assert_array_equal(values, _phi(order, x.reshape(3, 6)))


def test_spatial_weights_are_eq13_and_move_smoothly():
    z = (np.arange(75) + 0.5) * 0.864 / 75
    centre = spatial_weights(z, z[40])
    assert np.allclose(centre[38:43] * 35, [5, 8, 9, 8, 5]) and np.isclose(centre.sum(), 1.0)
    points = np.linspace(z[10], z[12], 41)
    rows = np.array([spatial_weights(z, p) for p in points])
    assert np.allclose(rows.sum(axis=1), 1.0)
    assert np.allclose(rows @ z, points)  # the force's centre follows the impact point exactly
    step = np.max(np.abs(np.diff(rows, axis=0)))  # alpha moves by 1/20 a step
    assert step < 1.0001 * (5 / 35) / 20  # the largest slope of a weight is 5/35 per slice


# ------------------------------------------------------------------------- admittance
def test_admittance_is_the_surface_velocity_at_tau_per_unit_impulse(paper_modes):
    points = np.array([[0.45, 0.55, 0.65], [0.70, 0.75, 0.80]])
    a = elastic_admittance(paper_modes, points, q_factor=10.0)
    assert a.shape == points.shape
    for index in np.ndindex(points.shape):
        response = impact(paper_modes, float(points[index]), impulse=-2.5, q_factor=10.0)
        # the same modal sum by two routes: rounding of 18 terms that partly cancel
        assert np.isclose(a[index], response.surface_velocity(TAU) / -2.5, rtol=1e-12, atol=0.0)
    shares = elastic_admittance(paper_modes, points, per_mode=True)
    assert shares.shape == points.shape + (18,)
    assert np.allclose(shares.sum(axis=-1), elastic_admittance(paper_modes, points), rtol=1e-12)


def test_admittance_is_smooth_in_the_impact_point(paper_modes):
    """No staircase: the weights move linearly between slices, so a(at) has no jumps."""
    points = np.linspace(0.1, 0.83, 500)
    a = elastic_admittance(paper_modes, points)
    first, second = np.diff(a), np.diff(a, 2)
    assert np.max(np.abs(second)) < 0.2 * np.max(np.abs(first))
    nearest = (np.round((points - paper_modes.z[0]) / (paper_modes.z[1] - paper_modes.z[0]))
               * (paper_modes.z[1] - paper_modes.z[0]) + paper_modes.z[0])
    staircase = elastic_admittance(paper_modes, nearest)  # what snapping to a slice would give
    assert np.max(np.abs(np.diff(staircase, 2))) > 2.0 * np.max(np.abs(second))


# ---------------------------------------------------------------- strain and breaking
def test_surface_strain_sign_follows_the_curvature(consistent_modes, bat):
    """For the low-frequency motion late on, phi ~ -dy/dz: pitcher-side strain ~ -R y''."""
    response = impact(consistent_modes, AT, impulse=-1.0, q_factor=INF, n_modes=4)
    t = np.array([3.1e-3, 4.4e-3, 5.7e-3])
    strain = response.surface_strain(t)[:, 1:-1]
    y = response.elastic_displacement(t)
    dz = consistent_modes.sliced.slice_length
    curvature = (y[:, 2:] - 2 * y[:, 1:-1] + y[:, :-2]) / dz**2  # at the slice centres
    from_curvature = -bat.radius(consistent_modes.z[1:-1]) * curvature
    faces = 0.5 * (from_curvature[:, 1:] + from_curvature[:, :-1])
    # same sign and shape; shear (S/Y ~ 1/14 for wood) and the grid keep them ~10 % apart
    assert np.corrcoef(strain.ravel(), faces.ravel())[0, 1] > 0.99
    assert np.max(np.abs(strain - faces)) < 0.15 * np.max(np.abs(faces))
    moment = response.bending_moment(t)
    stiffness_over_radius = bat.youngs_modulus * consistent_modes.sliced.face_area_moment \
        / bat.radius(response.face_z)
    assert np.allclose(moment, response.surface_strain(t) * stiffness_over_radius)


def test_inside_hits_stretch_the_catchers_side(paper_modes):
    """The paper's claim, checked in the model: hit inside the node the bat bends concave to the
    pitcher (the catcher's side stretched); an equal distance outside the node, the reverse."""
    node = float(paper_modes.nodes(3)[-1])
    inside = breaking_point(impact(paper_modes, node - 0.05, impulse=-1.0))
    outside = breaking_point(impact(paper_modes, node + 0.05, impulse=-1.0))
    assert inside.side == "catcher" and outside.side == "pitcher"
    flipped = breaking_point(impact(paper_modes, node - 0.05, impulse=+1.0))
    assert flipped.side == "pitcher" and np.isclose(flipped.strain, inside.strain)


# ------------------------------------------------------------------ causality and arrival
def test_complete_modal_sum_is_causal_and_truncation_leaks(bat):
    """Nothing can reach the knob before the fastest wave, sqrt(Y/rho): the complete modal sum
    (all 2N modes) keeps the knob still until then; truncated sums leak, less with more modes."""
    modes = bl.normal_modes(bat, 150, 300, scheme="consistent")
    fastest = math.sqrt(bat.youngs_modulus / bat.density)
    quiet = np.linspace(0.0, 0.8 * AT / fastest, 60)
    window = np.linspace(0.0, 6e-3, 601)

    def leak(response, elastic=False):
        peak = np.abs(response.displacement_at(window, 0.0, elastic=elastic)).max()
        return np.abs(response.displacement_at(quiet, 0.0, elastic=elastic)).max() / peak

    leaks = [leak(impact(modes, AT, q_factor=INF, n_modes=count)) for count in (10, 20, 40, 300)]
    assert leaks[-1] < 1e-9
    assert leaks[1] > 1e-6
    assert leaks[0] > leaks[1] > leaks[2] > leaks[3]
    complete = impact(modes, AT, q_factor=INF)
    assert arrival_time(complete, 0.0) > AT / fastest
    assert leak(complete, elastic=True) > 1e-5  # the rest frame moves the knob at once: it hides this


def test_arrival_time_interpolates_a_known_signal(paper_modes):
    """Threshold crossing of the knob, checked against a dense direct search."""
    response = impact(paper_modes, AT, q_factor=INF)
    dense = np.linspace(0.0, 6e-3, 60001)
    motion = np.abs(response.displacement_at(dense, 0.0))
    expected = dense[np.argmax(motion > 0.01 * motion.max())]
    # the grid search lands up to one step (1e-7 s) after the crossing; the package's interpolated
    # crossing and peak (found on its own grid) add less than another step
    assert abs(arrival_time(response, 0.0) - expected) < 2e-7
    assert arrival_time(response, [0.0, 0.15]).shape == (2,)


def test_a_pulse_callable_is_sampled_once_however_many_contact_times_are_asked(paper_modes):
    """arrival_time asks for thousands of times during contact: the callable is sampled on one fixed
    quadrature grid (per kernel set), not once per time, and the arrival matches the closed form."""
    calls = []

    def counted(t, duration):
        calls.append(np.size(t))
        return parabolic_pulse(t, duration)

    response = impact(paper_modes, AT, q_factor=INF, pulse=counted)
    calls.clear()
    quadrature = arrival_time(response, [0.0, 0.15], n_times=6001)
    assert len(calls) <= 3, f"the pulse was sampled {len(calls)} times"  # elastic, rigid G and D
    assert max(calls) < 2000, f"{max(calls)} samples in one call: the grid grew with the times asked"
    closed = arrival_time(impact(paper_modes, AT, q_factor=INF), [0.0, 0.15], n_times=6001)
    # the two paths agree to ~1e-13 of the peak (test above); that moves a threshold crossing on a
    # 1 microsecond grid by ~1e-13 of a step: 1e-12 s leaves a wide margin
    np.testing.assert_allclose(quadrature, closed, rtol=0, atol=1e-12)


# ------------------------------------------------------------------------ shapes
def test_shapes_and_read_only_results(paper_modes):
    response = impact(paper_modes, AT)
    assert response.amplitudes(1e-3).shape == (20,)
    assert response.displacement(np.zeros((2, 3))).shape == (2, 3, 75)
    assert response.bending_moment([0.0, 1e-3]).shape == (2, 74)
    assert response.surface_velocity(2e-3).shape == ()
    assert response.displacement_at([1e-3, 2e-3], [0.0, 0.5, 0.864]).shape == (2, 3)
    with pytest.raises(ValueError, match="read-only"):
        response.modal_forces[0] = 1.0
    assert np.all(response.amplitudes(-1e-3) == 0.0)


# ------------------------------------------------------------------------ bad input
def test_bad_input_gives_clear_errors(paper_modes):
    with pytest.raises(ValueError, match=r"impact point `at` must lie on the bat, 0 <= at <= 0\.864 "
                                         r"\(in m\); got 0\.91 m"):
        impact(paper_modes, 0.91)
    with pytest.raises(ValueError, match=r"must lie on the bat, 0 <= at <= 0\.864 .*got -0\.003 m"):
        impact(paper_modes, -0.003, spread="point")
    with pytest.raises(ValueError, match="`contact_time` must be positive"):
        impact(paper_modes, AT, contact_time=0.0)
    with pytest.raises(ValueError, match="`contact_time` must be a finite number"):
        impact(paper_modes, AT, contact_time=float("nan"))
    with pytest.raises(ValueError, match="`q_factor` must be positive"):
        impact(paper_modes, AT, q_factor=-1.0)
    with pytest.raises(ValueError, match="`q_factor` must exceed 0.5 for damping='modal'"):
        impact(paper_modes, AT, q_factor=0.4)
    with pytest.raises(ValueError, match="`damping` must be one of 'modal', 'envelope'"):
        impact(paper_modes, AT, damping="viscous")
    with pytest.raises(ValueError, match="`decay_rate` must be one of"):
        impact(paper_modes, AT, decay_rate="omega/4Q")
    with pytest.raises(ValueError, match="`pulse` must be one of 'parabolic', 'half-sine'"):
        impact(paper_modes, AT, pulse="gaussian")
    with pytest.raises(ValueError, match="must integrate to 1"):
        impact(paper_modes, AT, pulse=lambda t, d: 2.0 * parabolic_pulse(t, d))
    with pytest.raises(ValueError, match="`spread` must be one of"):
        impact(paper_modes, AT, spread="three-slice")
    with pytest.raises(ValueError, match="times `t` must be finite"):
        impact(paper_modes, AT).displacement([0.0, float("nan")])
    with pytest.raises(ValueError, match="impact point `at` must lie on the bat"):
        elastic_admittance(paper_modes, [0.5, float("nan")])
    with pytest.raises(ValueError, match="`n_modes` must satisfy 1 <= n_modes <= 20"):
        impact(paper_modes, AT, n_modes=21)
    with pytest.raises(TypeError, match="`modes` must be a batlab.NormalModes"):
        impact("modes", AT)
    with pytest.raises(TypeError):
        impact(paper_modes, AT, q=10.0)  # a misspelled keyword
    with pytest.raises(ValueError, match="envelope"):
        impact(paper_modes, AT, damping="Envelope")
    assert impact(paper_modes, AT, q_factor=0.4, damping="envelope").q_factor == 0.4


# ------------------------------------------------------------------------ plotting
def test_sting_views_return_figures_without_pyplot(paper_modes):
    from matplotlib.animation import FuncAnimation
    from matplotlib.figure import Figure

    from batlab.animation import sting_animation
    from batlab.plotting.sting import handle_motion_figure, sting_figure, strain_map_figure

    response = impact(paper_modes, AT, impulse=-1.0)
    figure = sting_figure(response)
    assert isinstance(figure, Figure) and len(figure.axes) == 6
    assert isinstance(handle_motion_figure(response), Figure)
    assert isinstance(strain_map_figure(response), Figure)
    animation = sting_animation(response)
    assert isinstance(animation, FuncAnimation)
    animation._draw_was_started = True  # not rendered here: silence the "deleted" warning
    assert figure._repr_png_().startswith(b"\x89PNG")
    assert "matplotlib.pyplot" not in matplotlib.sys.modules or not \
        matplotlib.sys.modules["matplotlib.pyplot"].get_fignums()


# ------------------------------------------------------------------------ hits near the ends
@pytest.mark.parametrize("spread", ["five-slice", "point"])
def test_a_hit_anywhere_on_the_bat_puts_the_whole_impulse_on_it(paper_modes, spread):
    z, dz = paper_modes.z, paper_modes.z[1] - paper_modes.z[0]
    points = np.linspace(0.0, 0.864, 2001)
    weights = np.array([spatial_weights(z, float(p), spread=spread) for p in points])
    assert np.all(weights >= 0.0)
    # Sums of at most 10 positive terms, renormalised: a few ulps of 1.
    np.testing.assert_allclose(weights.sum(axis=1), 1.0, rtol=0.0, atol=MARGIN * 10 * EPS)
    # Continuous in the impact point: each weight is u/s, u the interpolated stencil entry and s
    # the sum kept on the bat, both piecewise linear with slopes <= 1/dz (stencil entries <= 1),
    # u <= s and s >= 1/2 (at the very end 17.5 of 35 remain), so |d(u/s)| <= (|du| + |ds|)/s
    # <= 4 step/dz per grid step; a jump (a refused or mis-cut point) would be far larger.
    step = points[1] - points[0]
    assert np.abs(np.diff(weights, axis=0)).max() <= 4 * step / dz
    # Away from the ends the paper's stencil is untouched: the centroid is the impact point.
    half = 2 if spread == "five-slice" else 0
    inside = (points >= z[half]) & (points <= z[-1 - half])
    np.testing.assert_allclose(weights[inside] @ z, points[inside], rtol=0.0,
                               atol=MARGIN * 10 * 0.864 * EPS)  # 10 terms of size <= L
    # Near an end the centroid stays on the bat and moves inward, by at most 1.2 slices.
    centroid = weights @ z
    assert np.all((centroid >= z[0] - 1e-12) & (centroid <= z[-1] + 1e-12))
    assert np.all(np.abs(centroid - points) <= 1.2 * dz * (1 + 1e-9))


def test_the_elastic_recoil_takes_every_point_the_rigid_one_takes(paper_modes):
    bat = paper_modes.bat
    points = np.linspace(0.40, bat.length, 50)  # the natural grid, to the very end
    elastic = bl.exit_speed(bat, points, model="elastic", modes=paper_modes)
    rigid = bl.exit_speed(bat, points, model="rigid")
    assert np.all(np.isfinite(elastic)) and elastic.shape == rigid.shape == points.shape

