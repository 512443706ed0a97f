"""External and interaction forces (Sec. 3.3), as pure functions with a leading batch axis.

* bit-rock torque (Eq. 3.52 corrected, docs/model_notes.md row 1),
* borehole-wall impact, regularised Coulomb friction and the contact torque
  (Eqs. 3.55-3.63, docs/model_notes.md rows 4 and 10).

All inputs are arrays that broadcast against each other; the last axis of the
nodal quantities is the node index.
"""

from __future__ import annotations

import numpy as np

__all__ = ["bit_torque", "contact_kinematics", "regularised_sign", "wall_contact"]


def bit_torque(wob, bit_speed, a0: float, a1: float, a2: float, a3: float):
    """Bit-rock torque magnitude law (N m) acting *against* the rotation.

    ``T_bit = W_ob a0 (tanh(a1 w) + a2 w / (1 + a3 w^2))`` with the bit speed ``w``
    in rad/s (Eq. 3.52 with the ``w^2`` of docs/model_notes.md row 1).  It is odd in ``w``;
    the torque applied to the bit DOF is ``-T_bit``.
    """
    w = np.asarray(bit_speed, dtype=float)
    return np.asarray(wob, dtype=float) * a0 * (np.tanh(a1 * w) + a2 * w / (1.0 + a3 * w * w))


def regularised_sign(slip_velocity, regularisation: float):
    """``tanh(V_r * u)``: the smooth sign of the slip velocity used for friction (Eq. 3.60)."""
    return np.tanh(regularisation * np.asarray(slip_velocity, dtype=float))


def contact_kinematics(v, w, vd, wd, phid, clearance, outer_radius, stiffness):
    """The normal force ``N = k_s max(r - r_c, 0)`` (N), the unit normal ``(n_y, n_z) = (v, w) / r`` and the
    slip velocity ``u = R_o phi_dot + (v w_dot - w v_dot) / r`` (m/s) at the nodes (Eqs. 3.55, 3.59;
    :func:`wall_contact` for the conventions)."""
    v = np.asarray(v, dtype=float)
    w = np.asarray(w, dtype=float)
    r = np.hypot(v, w)
    touching = r > clearance
    normal = np.where(touching, stiffness * (r - clearance), 0.0)  # N >= 0
    safe_r = np.where(r > 0.0, r, 1.0)
    ny, nz = v / safe_r, w / safe_r
    r_thetadot = (v * wd - w * vd) / safe_r
    return normal, ny, nz, outer_radius * phid + r_thetadot


def wall_contact(v, w, vd, wd, phid, clearance, outer_radius, stiffness, friction, regularisation,
                 ecc_y=0.0, ecc_z=0.0):
    """Impact, friction and contact torque at the nodes (Eqs. 3.55-3.63).

    Parameters
    ----------
    v, w : array (..., n_nodes)
        Lateral displacements of the geometric centre (m).
    vd, wd : array (..., n_nodes)
        Lateral velocities (m/s).
    phid : array (..., n_nodes)
        Torsional speed (rad/s), absolute.
    clearance : array (n_nodes,)
        Radial clearance r_c (m), Eq. 3.58.
    outer_radius : array (n_nodes,)
        R_o = D_o / 2 (m).
    stiffness, friction, regularisation : float
        k_s (N/m), mu (-), V_r (s/m).
    ecc_y, ecc_z : array (..., n_nodes)
        Current eccentricity vector e (m) of the mass centre, for the lever arm
        b = R_0 - e of the contact torque (Eq. 3.61).

    Returns
    -------
    fy, fz, torque : arrays (..., n_nodes)
        Forces on v and w (N) and the torque on phi (N m).

    Notes
    -----
    Conventions: x points down the string, (x, y, z) is right handed and a
    positive torsion angle turns y towards z (Eq. 3.3).  With ``r = |(v, w)|`` the
    unit vector from the hole axis to the centre is ``n = (v, w)/r`` (Eq. 3.59) and
    ``t = (-n_z, n_y)`` is the direction of positive rotation.  The wall pushes
    back with ``N = k_s (r - r_c)`` along ``-n`` when ``r > r_c`` (Eq. 3.55).  The
    material point of the pipe at the contact moves along ``t`` with the slip
    velocity ``u = R_o phi_dot + r theta_dot`` (docs/model_notes.md row 10), where
    ``r theta_dot = (v wd - w vd)/r`` is the tangential velocity of the centre;
    friction ``-mu N tanh(V_r u) t`` opposes it (Eq. 3.60).  Rolling without slip,
    ``u = 0``, gives the backward whirl ``theta_dot = -phi_dot R_o / r_c`` (Eq. 5.4).
    The torque on phi is the x-component of ``b x f`` with ``b = R_0 - e``, R_0 the
    contact point relative to the centre (Eqs. 3.61-3.63, docs/model_notes.md row 4).
    """
    normal, ny, nz, slip = contact_kinematics(v, w, vd, wd, phid, clearance, outer_radius, stiffness)
    mu_n = friction * normal * regularised_sign(slip, regularisation)
    fy = -normal * ny + mu_n * nz
    fz = -normal * nz - mu_n * ny
    by = outer_radius * ny - ecc_y
    bz = outer_radius * nz - ecc_z
    torque = by * fz - bz * fy
    return fy, fz, torque
