"""Bit-rock torque and borehole-wall contact (Sec. 3.3, Eqs. 3.52, 3.55-3.63, 5.4).

Every expected value is derived here from the geometry of the contact (unit normal,
tangent, lever arm) or typed from the dissertation / docs/model_notes.md, never read back
from the library.
"""

from __future__ import annotations

import numpy as np
import pytest

from drillstring.forces import bit_torque, regularised_sign, wall_contact
from drillstring.regimes import rolling_whirl_frequency

# Table 5.1 (typed) and docs/model_notes.md §2
A0, A1, A2, A3 = 0.024, 1.910, 8.500, 5.470  # m, s, s, s^2
WOB = 220.0e3  # N
K_S = 1.0e6  # N/m
MU = 0.30
V_R = 1.0e4  # s/m
HOLE = 0.416  # m
R_O = 0.2420 / 2  # BHA 4 outer radius, m
R_C = (HOLE - 0.2420) / 2  # Eq. 3.58


def contact(v, w, vd, wd, phid, rc=R_C, ro=R_O, k=K_S, mu=MU, vr=V_R, ey=0.0, ez=0.0):
    return wall_contact(np.asarray(v, float), np.asarray(w, float), np.asarray(vd, float), np.asarray(wd, float),
                        np.asarray(phid, float), rc, ro, k, mu, vr, ey, ez)


def frame(v, w):
    """Outward unit normal n = (v, w)/r and the tangent t = (-n_z, n_y) of positive rotation."""
    r = np.hypot(v, w)
    ny, nz = v / r, w / r
    return r, (ny, nz), (-nz, ny)


# ------------------------------------------------------------------ bit torque (Eq. 3.52, docs/model_notes.md row 1)
def test_bit_torque_corrected_law_values():
    w = np.array([0.5, 1.0, 2.0, 4.18879, 10.0])
    expected = WOB * A0 * (np.tanh(A1 * w) + A2 * w / (1.0 + A3 * w**2))
    got = bit_torque(WOB, w, A0, A1, A2, A3)
    np.testing.assert_allclose(got, expected, rtol=1e-13)
    # the printed typo a2 w/(1 + a3 w) would differ by >10 % at 2 rad/s: the law is the w^2 one
    typo = WOB * A0 * (np.tanh(A1 * 2.0) + A2 * 2.0 / (1.0 + A3 * 2.0))
    assert abs(bit_torque(WOB, 2.0, A0, A1, A2, A3) - typo) > 0.1 * typo


def test_bit_torque_odd_limits_and_slope():
    w = np.linspace(-20, 20, 401)
    T = bit_torque(WOB, w, A0, A1, A2, A3)
    np.testing.assert_allclose(T, -T[::-1], atol=1e-9)  # odd (Fig. 3.4 symmetric about the origin)
    assert np.all(T[w > 0] > 0)  # a magnitude acting against the rotation
    # slope at rest: W a0 (a1 + a2);   w -> inf: W a0 (1 + a2/(a3 w)) -> W a0
    h = 1e-7
    slope = (bit_torque(WOB, h, A0, A1, A2, A3) - bit_torque(WOB, -h, A0, A1, A2, A3)) / (2 * h)
    assert slope == pytest.approx(WOB * A0 * (A1 + A2), rel=1e-6)
    big = 1e6
    assert bit_torque(WOB, big, A0, A1, A2, A3) == pytest.approx(WOB * A0 * (1 + A2 / (A3 * big)), rel=1e-12)
    # batch broadcasting: a (B,) speed with scalars
    assert bit_torque(WOB, np.ones((3, 1)), A0, A1, A2, A3).shape == (3, 1)


def test_regularised_sign():
    """Eq. 3.60's smooth sign: odd, the slope V_r at zero slip, tanh(1) = 0.76159... at u = 1/V_r, and
    the sign itself once V_r |u| is large."""
    u = np.array([-1.0, -1e-3, 0.0, 1e-6, 1.0])
    s = regularised_sign(u, V_R)
    np.testing.assert_array_equal(s, -regularised_sign(-u, V_R))
    assert s[2] == 0.0 and np.all(np.abs(s) <= 1.0)
    h = 1e-9
    assert regularised_sign(h, V_R) / h == pytest.approx(V_R, rel=1e-9)
    assert regularised_sign(1.0 / V_R, V_R) == pytest.approx(0.7615941559557649, rel=1e-15)
    assert regularised_sign(1.0, V_R) == 1.0 and regularised_sign(-1.0, V_R) == -1.0
    assert regularised_sign(1e-3, 10.0) == pytest.approx(0.01, rel=1e-4)  # a soft law: linear in u


# ------------------------------------------------------------------ wall contact
@pytest.fixture
def rng():
    return np.random.default_rng(20240613)


def random_state(rng, n, r_lo, r_hi):
    r = rng.uniform(r_lo, r_hi, n)
    a = rng.uniform(-np.pi, np.pi, n)
    v, w = r * np.cos(a), r * np.sin(a)
    vd, wd = rng.normal(0, 0.5, n), rng.normal(0, 0.5, n)
    phid = rng.uniform(-5, 15, n)
    return v, w, vd, wd, phid


def test_no_force_inside_clearance(rng):
    v, w, vd, wd, phid = random_state(rng, 2000, 0.0, 0.999 * R_C)
    ey, ez = 0.01 * np.cos(phid), 0.01 * np.sin(phid)
    fy, fz, tq = contact(v, w, vd, wd, phid, ey=ey, ez=ez)
    assert np.all(fy == 0) and np.all(fz == 0) and np.all(tq == 0)
    # the centred string (r = 0) is a valid state too
    fy, fz, tq = contact(0.0, 0.0, 0.1, -0.2, 3.0)
    assert fy == 0 and fz == 0 and tq == 0


def test_normal_force_restoring_and_linear(rng):
    """Without friction the wall force is -k (r - r_c) n: radial, inward, Eq. 3.55."""
    v, w, vd, wd, phid = random_state(rng, 2000, 1.0001 * R_C, 1.5 * R_C)
    fy, fz, tq = contact(v, w, vd, wd, phid, mu=0.0)
    r, (ny, nz), _ = frame(v, w)
    N = K_S * (r - R_C)
    np.testing.assert_allclose(fy, -N * ny, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(fz, -N * nz, rtol=1e-12, atol=1e-9)
    assert np.all(fy * v + fz * w < 0)  # pointing back to the hole axis
    # radial force through the geometric centre: no torque about it when e = 0
    np.testing.assert_allclose(tq, 0.0, atol=1e-9 * N.max() * R_O)
    # per-node clearance and stiffness scale as they should (node axis last)
    rc = np.array([0.05, 0.08])
    f2 = wall_contact(np.array([[0.06, 0.09]]), np.zeros((1, 2)), np.zeros((1, 2)), np.zeros((1, 2)),
                      np.zeros((1, 2)), rc, np.array([0.1, 0.1]), 2 * K_S, 0.0, V_R)
    np.testing.assert_allclose(f2[0], [[-2 * K_S * 0.01, -2 * K_S * 0.01]], rtol=1e-12)


def test_friction_opposes_slip_and_is_coulomb(rng):
    """Tangential force mu N tanh(V_r u) against the slip u = R_o phi_dot + r theta_dot (Eq. 3.60, row 10)."""
    v, w, vd, wd, phid = random_state(rng, 4000, 1.001 * R_C, 1.3 * R_C)
    fy, fz, tq = contact(v, w, vd, wd, phid)
    r, (ny, nz), (ty, tz) = frame(v, w)
    N = K_S * (r - R_C)
    f_n = fy * ny + fz * nz
    f_t = fy * ty + fz * tz
    np.testing.assert_allclose(f_n, -N, rtol=1e-12, atol=1e-9)  # friction adds nothing radial
    # slip velocity of the contact point, from the kinematics: the centre's velocity along t plus the
    # surface speed R_o phi_dot of the rotating pipe
    slip = (vd * ty + wd * tz) + R_O * phid
    power = f_t * slip
    assert np.all(power <= 1e-12)
    assert np.mean(power < 0) > 0.99
    np.testing.assert_allclose(np.abs(f_t), MU * N * np.abs(np.tanh(V_R * slip)), rtol=1e-10, atol=1e-9)
    # |f| <= sqrt(1 + mu^2) N (friction cone)
    assert np.all(np.hypot(fy, fz) <= np.sqrt(1 + MU**2) * N * (1 + 1e-12))


def test_contact_torque_sign_and_lever_arm(rng):
    # pipe turning forward (phi_dot > 0), no whirl, touching at +y: the wall brakes it
    r = R_C + 1e-3
    N = K_S * 1e-3
    fy, fz, tq = contact(r, 0.0, 0.0, 0.0, 10.0)
    assert fy == pytest.approx(-N, rel=1e-12)
    assert fz == pytest.approx(-MU * N, rel=1e-12)  # pushes the centre against the rotation (backward whirl)
    assert tq == pytest.approx(-MU * N * R_O, rel=1e-12)  # torque opposes the rotation
    fy, fz, tq = contact(r, 0.0, 0.0, 0.0, -10.0)
    assert tq == pytest.approx(+MU * N * R_O, rel=1e-12)
    # general state with eccentricity: T_x = (b x f)_x, b = R_o n - e (Eqs. 3.61-3.63), by np.cross
    v, w, vd, wd, phid = random_state(rng, 500, 1.001 * R_C, 1.3 * R_C)
    e = 0.05 * 0.242
    psi = rng.uniform(0, 2 * np.pi, v.size)
    ey, ez = e * np.cos(psi), e * np.sin(psi)
    fy, fz, tq = contact(v, w, vd, wd, phid, ey=ey, ez=ez)
    r, (ny, nz), _ = frame(v, w)
    b = np.stack([np.zeros_like(v), R_O * ny - ey, R_O * nz - ez], axis=-1)  # (x, y, z)
    f = np.stack([np.zeros_like(v), fy, fz], axis=-1)
    np.testing.assert_allclose(tq, np.cross(b, f)[:, 0], rtol=1e-10, atol=1e-9)
    # with e = 0 the torque is R_o times the tangential force
    fy0, fz0, tq0 = contact(v, w, vd, wd, phid)
    _, _, (ty, tz) = frame(v, w)
    np.testing.assert_allclose(tq0, R_O * (fy0 * ty + fz0 * tz), rtol=1e-10, atol=1e-9)


def test_rolling_whirl_has_no_slip(rng):
    """Eq. 5.4: theta_dot = -Omega R_o / r_c makes the contact point roll (slip 0, no friction)."""
    omega = 2 * np.pi * 60 / 60  # 60 rpm
    theta_dot = float(rolling_whirl_frequency(omega, R_O, R_C))
    assert theta_dot == pytest.approx(-omega * R_O / R_C, rel=1e-14)
    assert theta_dot < 0  # backward
    a = rng.uniform(0, 2 * np.pi, 64)
    r = R_C * (1 + 1e-10)  # just touching the wall
    v, w = r * np.cos(a), r * np.sin(a)
    vd, wd = -r * theta_dot * np.sin(a), r * theta_dot * np.cos(a)  # circular whirl at theta_dot
    fy, fz, tq = contact(v, w, vd, wd, np.full_like(a, omega))
    _, (ny, nz), (ty, tz) = frame(v, w)
    N = K_S * (np.hypot(v, w) - R_C)
    f_t = fy * ty + fz * tz
    assert np.all(N > 0)
    assert np.all(np.abs(f_t) < 1e-3 * MU * N)  # rolling: friction vanishes
    # control: the same normal load with the whirl speed doubled slides, friction saturates at mu N
    fy2, fz2, _ = contact(v, w, 2 * vd, 2 * wd, np.full_like(a, omega))
    f_t2 = fy2 * ty + fz2 * tz
    np.testing.assert_allclose(np.abs(f_t2), MU * N, rtol=1e-6)
    # backward slip (whirl faster than rolling) gives a forward friction force on the centre
    assert np.all(f_t2 > 0)
