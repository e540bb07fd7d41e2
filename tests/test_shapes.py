"""Shape measures of a bent fibre (thesis Sec. 4.2, 4.4, App. B 2.1, App. C) on synthetic fibres.

The synthetic wavy fibre is a chain of ``Nr`` equal chords inscribed in the planar sine
``z' = A sin(2 pi x'/L)``, ``x'`` in ``[-L/2, L/2]``: its joints lie on the curve and its two
free ends on the axis, so its end-to-end vector is the sine's axis and its length is ``L``.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq
from scipy.spatial.transform import Rotation

from fibrepro.jeffery import unit_vector
from fibrepro.micromechanics.hsiao_daniel import wavy_compliance
from fibrepro.micromechanics.tandon_weng import (
    Constituents,
    tandon_weng_constants,
    transversely_isotropic_compliance,
)
from fibrepro.micromechanics.voigt import rotate_voigt, voigt_to_tensor
from fibrepro.shapes import (
    angles_from_direction,
    end_to_end,
    fit_sine,
    listing_beta,
    listing_waviness,
    local_coordinates,
    plane_angle_beta,
    plane_reference_axes,
    rotation_matrix,
    waviness,
    waviness_alpha,
)

TWO_PI = 2.0 * np.pi
E3 = np.array([0.0, 0.0, 1.0])
# joints exactly on the curve: the fit is exact; measured worst case ~1e-15
EXACT = 1e-10


# --- synthetic fibres ---------------------------------------------------------------------

@functools.cache
def inscribed_sine(A_over_L: float, Nr: int) -> np.ndarray:
    """Nr + 1 points (x', z') of an equal-chord chain inscribed in A sin(2 pi x'/L), L = 1."""
    k, A = TWO_PI, A_over_L

    def z(x: float) -> float:
        return A * np.sin(k * x)

    def march(c: float) -> list[float]:
        xs = [-0.5]
        for _ in range(Nr):
            x0, z0 = xs[-1], z(xs[-1])
            xs.append(brentq(lambda x, x0=x0, z0=z0: (x - x0) ** 2 + (z(x) - z0) ** 2 - c * c,
                             x0, x0 + 2.0 * c, xtol=1e-16, rtol=1e-15))
        return xs

    c_lo, c_hi = 1.0 / Nr, np.sqrt(1.0 + (k * A) ** 2) / Nr  # chord bounds: straight, max slope
    c = brentq(lambda c: march(c)[-1] - 0.5, c_lo, c_hi, xtol=1e-16, rtol=1e-15)
    x = np.array(march(c))
    x[-1] = 0.5
    return np.stack([x, z(x)], axis=-1)


def rods_from_points(P: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """Rods (r, p, N) as the chords between consecutive points P (..., Nr + 1, 3)."""
    chord = np.diff(P, axis=-2)
    length = np.linalg.norm(chord, axis=-1)
    return 0.5 * (P[..., 1:, :] + P[..., :-1, :]), chord / length[..., None], 0.5 * length.mean()


def wave_frame(direction: np.ndarray, beta: float) -> np.ndarray:
    """Rows x', y', z' built from the text's definition of beta (not from rotation_matrix).

    z' = cos(beta) w + sin(beta) n with w the upward perpendicular of x' in the vertical
    plane through x' and x3, n = x' x x3 / |x' x x3|; y' = z' x x' (right-handed frame).
    """
    e = direction / np.linalg.norm(direction)
    w = E3 - (e @ E3) * e
    w /= np.linalg.norm(w)
    n = np.cross(e, E3)
    n /= np.linalg.norm(n)
    z_axis = np.cos(beta) * w + np.sin(beta) * n
    return np.stack([e, np.cross(z_axis, e), z_axis])


def wavy_fibre(A_over_L: float, Nr: int, frame: np.ndarray, shift: np.ndarray,
               scale: float = 1.0) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
    """Inscribed sine placed with local axes ``frame`` (rows x', y', z'); also its points."""
    xz = inscribed_sine(A_over_L, Nr)
    local = np.stack([xz[:, 0], np.zeros(Nr + 1), xz[:, 1]], axis=-1) * scale
    P = local @ frame + shift
    r, p, N = rods_from_points(P)
    return r, p, N, P


def random_chain(rng: np.random.Generator, Nr: int, N: float, bend: float) -> tuple[
        np.ndarray, np.ndarray]:
    """A connected, generally non-planar chain of Nr rods with random bends."""
    p = np.empty((Nr, 3))
    p[0] = rng.normal(size=3)
    p[0] /= np.linalg.norm(p[0])
    for i in range(1, Nr):
        q = p[i - 1] + bend * rng.normal(size=3)
        p[i] = q / np.linalg.norm(q)
    r = np.empty((Nr, 3))
    r[0] = rng.normal(size=3) * 10.0
    for i in range(1, Nr):
        r[i] = r[i - 1] + N * (p[i - 1] + p[i])
    return r, p


angles = st.floats(0.0, TWO_PI)
polar = st.floats(0.05, np.pi - 0.05)
shifts = st.lists(st.floats(-100.0, 100.0), min_size=3, max_size=3).map(np.array)
ratios = st.sampled_from([0.01, 0.05, 0.1, 0.15])
rod_counts = st.sampled_from([3, 4, 7, 10, 30])


def angle_diff(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance between angles on the circle."""
    return np.abs(np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b)))))


# --- (a) straight fibres ------------------------------------------------------------------

@given(theta=st.floats(0.0, np.pi), phi=angles, Nr=st.integers(1, 40),
       N=st.floats(0.5, 5.0), shift=shifts)
def test_straight_fibre_has_no_waviness(theta, phi, Nr, N, shift):
    e = unit_vector(theta, phi)
    s = (2 * np.arange(Nr) + 1 - Nr) * N  # rod centres along the axis
    r = shift + s[:, None] * e
    p = np.tile(e, (Nr, 1))
    direction, length = end_to_end(r, p, N)
    np.testing.assert_allclose(direction, e, atol=1e-12)
    np.testing.assert_allclose(length, 2 * N * Nr, rtol=1e-12)
    assert waviness(r, p, N) <= 1e-12
    assert waviness(r, p, N, points="centres") <= 1e-12
    assert plane_angle_beta(r, p, N) == 0.0  # no plane: the beta = 0 reference
    fit = fit_sine(r, p, N)
    np.testing.assert_allclose(fit.rotation[0], e, atol=1e-12)


# --- (b) planar sine: known A/L and beta --------------------------------------------------

@given(A_over_L=ratios, Nr=rod_counts, theta=polar, phi=angles, beta=angles, shift=shifts,
       scale=st.floats(0.5, 200.0))
def test_inscribed_sine_gives_known_waviness_and_beta(A_over_L, Nr, theta, phi, beta, shift,
                                                      scale):
    frame = wave_frame(unit_vector(theta, phi), beta)
    r, p, N, _ = wavy_fibre(A_over_L, Nr, frame, shift, scale)
    fit = fit_sine(r, p, N)
    np.testing.assert_allclose(fit.length, scale, rtol=1e-12)
    np.testing.assert_allclose(fit.direction, frame[0], atol=1e-12)
    np.testing.assert_allclose(fit.A_over_L, A_over_L, rtol=EXACT)
    np.testing.assert_allclose(fit.alpha, TWO_PI * A_over_L, rtol=EXACT)
    np.testing.assert_allclose(waviness_alpha(r, p, N), TWO_PI * A_over_L, rtol=EXACT)
    assert angle_diff(fit.beta, beta) < 1e-9
    assert 0.0 <= fit.beta < TWO_PI
    np.testing.assert_allclose(fit.deflection, frame[2], atol=1e-9)


@pytest.mark.parametrize("seed", range(5))
def test_generic_rotation_and_translation(seed):
    """A sine in the x1-x3 plane (wave along x3), turned by a random rotation R."""
    R = Rotation.random(random_state=seed).as_matrix()
    shift = np.random.default_rng(seed).normal(size=3) * 50.0
    r0, p0, N, _ = wavy_fibre(0.08, 12, np.eye(3), np.zeros(3), 40.0)
    r, p = r0 @ R.T + shift, p0 @ R.T
    fit0, fit = fit_sine(r0, p0, N), fit_sine(r, p, N)
    np.testing.assert_allclose(fit0.deflection, E3, atol=1e-12)
    np.testing.assert_allclose(fit.A_over_L, 0.08, rtol=EXACT)
    np.testing.assert_allclose(fit.direction, R[:, 0], atol=1e-12)
    np.testing.assert_allclose(fit.deflection, R[:, 2], atol=1e-10)
    w, n = plane_reference_axes(R[:, 0])  # beta is the angle of z' = R e3 from w toward n
    expected = np.mod(np.arctan2(R[:, 2] @ n, R[:, 2] @ w), TWO_PI)
    assert angle_diff(fit.beta, expected) < 1e-10
    # the frame of the fit is R's: rows of Q = columns of R (x', y', z' = R e1, R e2, R e3)
    np.testing.assert_allclose(fit.rotation, R.T, atol=1e-10)


NR_CONVERGENCE = (4, 8, 16, 32, 64, 128)


def test_convergence_with_rod_count():
    """Joints (the listing): exact for every Nr >= 3. Centres: A low by ~ c / Nr^2.

    Measured at A/L = 0.1: c = 5.38 (pi^2/2 = 4.93 is the small-amplitude limit for chords
    equally spaced in x'; equal chords crowd where the curve is steep); Nr = 30: -0.60 %.
    """
    A_over_L = 0.1
    frame = wave_frame(unit_vector(1.0, 2.0), 0.7)
    err_joints, err_centres = [], []
    for Nr in NR_CONVERGENCE:
        r, p, N, _ = wavy_fibre(A_over_L, Nr, frame, np.ones(3))
        err_joints.append(abs(waviness(r, p, N) / A_over_L - 1.0))
        err_centres.append(abs(waviness(r, p, N, points="centres") / A_over_L - 1.0))
    assert max(err_joints) < EXACT
    err = np.array(err_centres)
    order = -np.diff(np.log(err)) / np.log(2.0)
    assert np.all(np.abs(order[1:] - 2.0) < 0.05), order  # Nr = 4 -> 8 gives 1.83
    leading = err * np.array(NR_CONVERGENCE, dtype=float) ** 2
    assert np.pi**2 / 2 < leading[-1] < 1.1 * np.pi**2 / 2, leading


def test_two_rods_are_degenerate_and_give_zero():
    """Two equal rods put the joint at x' = 0, where sin = 0: minimum-norm A = 0."""
    r, p, N = rods_from_points(np.array([[0.0, 0, 0], [1.0, 0, 1.0], [2.0, 0, 0]]))
    assert waviness(r, p, N) == 0.0
    assert np.isnan(listing_waviness(r, p, np.tile([0.0, 0, 1], (2, 1)), N))


# --- (c) rotation matrix ------------------------------------------------------------------

def Rx(a):  # thesis Eq. C.4
    return np.array([[1, 0, 0], [0, np.cos(a), np.sin(a)], [0, -np.sin(a), np.cos(a)]])


def Ry(m):  # thesis Eq. C.5
    return np.array([[np.cos(m), 0, -np.sin(m)], [0, 1, 0], [np.sin(m), 0, np.cos(m)]])


def Rz(g):  # thesis Eq. C.6
    return np.array([[np.cos(g), np.sin(g), 0], [-np.sin(g), np.cos(g), 0], [0, 0, 1]])


@given(theta=st.floats(0.0, np.pi), phi=angles, beta=angles)
def test_rotation_matrix_is_appendix_c_product(theta, phi, beta):
    Q = rotation_matrix(theta, phi, beta)
    np.testing.assert_allclose(Q @ Q.T, np.eye(3), atol=1e-14)
    assert np.linalg.det(Q) == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(Q[0], unit_vector(theta, phi), atol=1e-15)
    R = Rz(-phi) @ Ry(np.pi / 2 - theta) @ Rx(-beta)  # Eq. C.7
    np.testing.assert_allclose(Q, R.T, atol=1e-14)


def test_rotation_matrix_broadcasts():
    rng = np.random.default_rng(1)
    th, ph, be = rng.uniform(0, np.pi, (4, 1)), rng.uniform(0, TWO_PI, (1, 5)), 0.3
    Q = rotation_matrix(th, ph, be)
    assert Q.shape == (4, 5, 3, 3)
    np.testing.assert_allclose(Q[2, 3], rotation_matrix(th[2, 0], ph[0, 3], be))


@given(theta=st.floats(0.0, np.pi), phi=angles)
def test_angles_from_direction_round_trip(theta, phi):
    e = unit_vector(theta, phi)
    th, ph = angles_from_direction(3.0 * e)
    np.testing.assert_allclose(unit_vector(th, ph), e, atol=1e-14)
    assert 0.0 <= th <= np.pi
    assert 0.0 <= ph < TWO_PI


@pytest.mark.parametrize("sign", [1.0, -1.0])
@pytest.mark.parametrize("beta", [0.0, 1.0, 4.0])
def test_fibre_along_x3(sign, beta):
    """At the poles Q depends on phi + beta (theta = 0) or phi - beta (theta = pi) only, and
    round-off in x' sets phi: the frame Q(theta, phi, beta) of the fit is still the fibre's."""
    th, ph = angles_from_direction([0.0, 0.0, sign])
    frame = rotation_matrix(th, ph, beta)
    r, p, N, _ = wavy_fibre(0.05, 9, frame, np.zeros(3), 10.0)
    fit = fit_sine(r, p, N)
    np.testing.assert_allclose(fit.rotation, frame, atol=1e-10)
    np.testing.assert_allclose(fit.deflection, frame[2], atol=1e-10)
    assert angle_diff(fit.phi + sign * fit.beta, ph + sign * beta) < 1e-10


# --- (d) Q maps the fibre into the Hsiao-Daniel axes --------------------------------------

@settings(max_examples=30)
@given(A_over_L=ratios, Nr=rod_counts, theta=polar, phi=angles, beta=angles, shift=shifts)
def test_q_maps_fibre_into_local_frame(A_over_L, Nr, theta, phi, beta, shift):
    frame = wave_frame(unit_vector(theta, phi), beta)
    r, p, N, P = wavy_fibre(A_over_L, Nr, frame, shift, 30.0)
    fit = fit_sine(r, p, N)
    Q = rotation_matrix(fit.theta, fit.phi, fit.beta)
    mid = 0.5 * (P[0] + P[-1])
    local = (P - mid) @ Q.T  # columns x', y', z'
    L = fit.length
    np.testing.assert_allclose(local[[0, -1], 0], [-L / 2, L / 2], atol=1e-10)
    np.testing.assert_allclose(local[:, 1], 0.0, atol=1e-10)  # y' normal to the wave plane
    np.testing.assert_allclose(local[:, 2], A_over_L * L * np.sin(TWO_PI * local[:, 0] / L),
                               atol=1e-10)  # the wave is along z', +A sin(2 pi x'/L)
    loc = local_coordinates(r, p, N)
    np.testing.assert_allclose(loc.x, local[1:-1, 0], atol=1e-10)
    np.testing.assert_allclose(loc.offset @ fit.direction, 0.0, atol=1e-10)


def test_global_wavy_compliance_has_hsiao_daniel_axes():
    """Rotating the wavy lamina by Q^T (Eq. 4.6) puts E_x' along the end-to-end vector,
    E_y' along the normal of the wave plane and E_z' along the in-plane waviness direction."""
    S_lam = transversely_isotropic_compliance(tandon_weng_constants(
        Constituents(Ef=100.0, nu_f=0.30, Em=1.0, nu_m=0.35, Vf=0.03, ar=30.0)))
    A_over_L = 0.05
    S_bar = wavy_compliance(S_lam, A_over_L)
    assert S_bar[2, 2] > 1.01 * S_bar[1, 1]  # z' and y' are distinguishable
    frame = wave_frame(unit_vector(0.9, 4.0), 2.5)
    r, p, N, _ = wavy_fibre(A_over_L, 30, frame, np.zeros(3), 60.0)
    fit = fit_sine(r, p, N)
    np.testing.assert_allclose(fit.A_over_L, A_over_L, rtol=EXACT)
    S_global = voigt_to_tensor(rotate_voigt(S_bar, fit.rotation.T, kind="compliance"),
                               "compliance")

    def compliance_along(v):
        return np.einsum("ijkl,i,j,k,l->", S_global, v, v, v, v)

    plane_normal = np.cross(frame[0], frame[2])  # independent of Q
    for axis, slot in ((frame[0], 0), (plane_normal, 1), (frame[2], 2)):
        assert compliance_along(axis) == pytest.approx(S_bar[slot, slot], rel=1e-10)


# --- (e) invariances ----------------------------------------------------------------------

@given(seed=st.integers(0, 2**32 - 1), Nr=st.integers(3, 30), bend=st.floats(0.0, 0.6))
def test_reversal_invariance(seed, Nr, bend):
    rng = np.random.default_rng(seed)
    N = float(rng.uniform(0.5, 3.0))
    r, p = random_chain(rng, Nr, N, bend)
    fit, rev = fit_sine(r, p, N), fit_sine(r[::-1], -p[::-1], N)
    np.testing.assert_allclose(rev.A_over_L, fit.A_over_L, rtol=1e-9, atol=1e-14)
    np.testing.assert_allclose(rev.direction, -fit.direction, atol=1e-12)
    if fit.A_over_L > 1e-6:
        # x' -> -x' flips the sine, so z' -> -z', y' is kept and beta -> pi - beta
        np.testing.assert_allclose(rev.deflection, -fit.deflection, atol=1e-8)
        assert angle_diff(rev.beta, np.pi - fit.beta) < 1e-8
        np.testing.assert_allclose(rev.rotation[1], fit.rotation[1], atol=1e-8)


@given(seed=st.integers(0, 2**32 - 1), Nr=st.integers(2, 20), bend=st.floats(0.0, 0.6))
def test_rigid_motion_invariance(seed, Nr, bend):
    rng = np.random.default_rng(seed)
    r, p = random_chain(rng, Nr, 1.0, bend)
    R = Rotation.random(random_state=rng).as_matrix()
    moved = fit_sine(r @ R.T + rng.normal(size=3) * 20.0, p @ R.T, 1.0)
    fit = fit_sine(r, p, 1.0)
    np.testing.assert_allclose(moved.A_over_L, fit.A_over_L, rtol=1e-8, atol=1e-13)
    if fit.A_over_L > 1e-6:
        np.testing.assert_allclose(moved.deflection, fit.deflection @ R.T, atol=1e-7)


def test_leading_axes_are_vectorised():
    rng = np.random.default_rng(7)
    chains = [[random_chain(rng, 11, 1.0, 0.4) for _ in range(3)] for _ in range(2)]
    r = np.array([[c[0] for c in row] for row in chains])
    p = np.array([[c[1] for c in row] for row in chains])
    fit = fit_sine(r, p, 1.0)
    assert fit.beta.shape == (2, 3) and fit.rotation.shape == (2, 3, 3, 3)
    for i in range(2):
        for j in range(3):
            one = fit_sine(r[i, j], p[i, j], 1.0)
            np.testing.assert_allclose(fit.A_over_L[i, j], one.A_over_L, rtol=1e-13)
            np.testing.assert_allclose(fit.beta[i, j], one.beta, atol=1e-13)
            np.testing.assert_allclose(fit.rotation[i, j], one.rotation, atol=1e-13)
    direction, length = end_to_end(r, p, 1.0)
    assert direction.shape == (2, 3, 3) and length.shape == (2, 3)


def test_symmetric_bow_has_no_full_wave_amplitude():
    """A C-shaped (half-wave) bow is even about the midpoint: the full-wave fit gives 0."""
    s = np.linspace(-0.5, 0.5, 21)
    # a circular arc is not an equal-chord chain on a sine, but it is one on a circle
    ang = s * 1.2
    P = np.stack([np.sin(ang), np.zeros_like(ang), np.cos(ang)], axis=-1)
    r, p, N = rods_from_points(P)
    assert waviness(r, p, N) < 1e-12


# --- the listing's own formulas -----------------------------------------------------------

@settings(max_examples=30)
@given(A_over_L=ratios, Nr=rod_counts, theta=polar, phi=angles, beta=angles, shift=shifts)
def test_listing_formulas_agree_when_u_lies_along_z(A_over_L, Nr, theta, phi, beta, shift):
    frame = wave_frame(unit_vector(theta, phi), beta)
    r, p, N, _ = wavy_fibre(A_over_L, Nr, frame, shift, 30.0)
    # body-fixed vectors in the wave plane, on the +z' side (normal to each rod)
    u = frame[2] - np.sum(frame[2] * p, axis=-1, keepdims=True) * p
    u /= np.linalg.norm(u, axis=-1, keepdims=True)
    np.testing.assert_allclose(listing_waviness(r, p, u, N), waviness(r, p, N), rtol=1e-9)
    fit = fit_sine(r, p, N)
    assert angle_diff(listing_beta(fit.direction, frame[2]), fit.beta) < 1e-9


def test_listing_sign_from_u_can_spoil_the_fit():
    """The listing signs each joint's offset by u_j: alternating u_j changes A/L."""
    frame = wave_frame(unit_vector(1.0, 0.5), 0.0)
    r, p, N, _ = wavy_fibre(0.1, 10, frame, np.zeros(3), 30.0)
    u = np.tile(frame[2], (10, 1)) * np.where(np.arange(10) % 2, -1.0, 1.0)[:, None]
    assert abs(listing_waviness(r, p, u, N) - 0.1) > 0.01
    np.testing.assert_allclose(waviness(r, p, N), 0.1, rtol=EXACT)


def test_listing_folds_joints_beyond_the_head():
    """The listing's |x' . (head - joint)| mirrors a joint that projects past the head."""
    P = np.array([[0.0, 0, 0], [2.0, 0, 0], [4.0, 0, 0], [2.4, 0, 1.2]])  # a hooked end
    r, p, N = rods_from_points(P)
    loc = local_coordinates(r, p, N)
    assert loc.x[-1] > loc.length / 2  # joint 2 lies beyond the head along x'
    fit = fit_sine(r, p, N)
    u = np.tile(fit.deflection, (3, 1))
    assert abs(listing_waviness(r, p, u, N) - fit.A_over_L) > 0.1 * fit.A_over_L


def test_the_errata_page_quotes_the_hooked_fibres_waviness():
    """book/errata.md ("Folded joints"): on the hooked fibre above the listing's formula
    gives A/L = "0.577" against the sine fit's "0.192" (the page's printed digits)."""
    from tests.conftest import ROOT
    from tests.test_prose_numbers import matches, numbers

    P = np.array([[0.0, 0, 0], [2.0, 0, 0], [4.0, 0, 0], [2.4, 0, 1.2]])
    r, p, N = rods_from_points(P)
    fit = fit_sine(r, p, N)
    listing = listing_waviness(r, p, np.tile(fit.deflection, (3, 1)), N)
    on_page = numbers((ROOT / "book" / "errata.md").read_text(encoding="utf-8"))
    for printed, value in (("0.577", listing), ("0.192", fit.A_over_L)):
        assert printed in on_page and matches(printed, value), (printed, value)


@given(theta=polar, phi=angles, beta=angles)
def test_listing_beta_is_angle_of_u(theta, phi, beta):
    Q = rotation_matrix(theta, phi, beta)
    assert angle_diff(listing_beta(Q[0], Q[2]), beta) < 1e-9


def test_listing_beta_undefined_cases():
    assert np.isnan(listing_beta([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]))  # x' along x3
    assert np.isnan(listing_beta([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]))  # u . w = 0: no branch


# --- (f) bad input ------------------------------------------------------------------------

def straight(Nr: int = 4) -> tuple[np.ndarray, np.ndarray]:
    r = np.zeros((Nr, 3))
    r[:, 0] = 2.0 * np.arange(Nr)
    return r, np.tile([1.0, 0.0, 0.0], (Nr, 1))


@pytest.mark.parametrize("func", [end_to_end, waviness, plane_angle_beta, fit_sine,
                                  local_coordinates])
def test_bad_input_names_the_argument(func):
    r, p = straight()
    with pytest.raises(ValueError, match=r"^r must have shape"):
        func(r[:, :2], p, 1.0)
    with pytest.raises(ValueError, match=r"^r must have shape"):
        func(r[0], p, 1.0)
    with pytest.raises(ValueError, match=r"^p must have shape"):
        func(r, p[:0], 1.0)
    with pytest.raises(ValueError, match=r"^r and p must have the same shape"):
        func(r, p[:3], 1.0)
    bad = r.copy()
    bad[1, 2] = np.nan
    with pytest.raises(ValueError, match=r"^r must be finite"):
        func(bad, p, 1.0)
    bad = p.copy()
    bad[0, 0] = np.inf
    with pytest.raises(ValueError, match=r"^p must be finite"):
        func(r, bad, 1.0)
    with pytest.raises(ValueError, match=r"^p must hold unit rod directions"):
        func(r, 2.0 * p, 1.0)
    for N in (0.0, -1.0, np.nan, np.inf, "one"):
        with pytest.raises(ValueError, match=r"^N \(rod half-length\)"):
            func(r, p, N)
    # two rods folded back on each other: the ends meet
    r2 = np.zeros((2, 3))
    p2 = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match=r"end-to-end vector .* zero length"):
        func(r2, p2, 1.0)


def test_bad_points_and_angles():
    r, p = straight()
    with pytest.raises(ValueError, match="points"):
        waviness(r, p, 1.0, points="ends")
    with pytest.raises(ValueError, match="theta"):
        rotation_matrix(np.nan, 0.0, 0.0)
    with pytest.raises(ValueError, match="phi"):
        rotation_matrix(0.0, np.inf, 0.0)
    with pytest.raises(ValueError, match="beta"):
        rotation_matrix(0.0, 0.0, np.nan)
    with pytest.raises(ValueError, match="p must be non-zero"):
        angles_from_direction([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"^u must have the shape"):
        listing_waviness(r, p, p[:2], 1.0)
