"""Compiled per-step loops of the restricted central-difference kernel.

numba (``_jit``, the options of :mod:`drillstring._numba`: ``error_model="numpy"``, IEEE arithmetic, no ``fastmath``) fuses the
elementwise work of one step of :class:`drillstring.projected_forces.RestrictedForces` and of the diagonal update of
:class:`drillstring.integrator.CentralDifference` into single passes, instead of a dozen numpy
passes with temporaries.  The formulas are those of the model (``EccentricElements.at_gauss_points``,
:func:`drillstring.forces.wall_contact`, :func:`drillstring.forces.bit_torque`); only the order of
the floating-point operations differs (round-off, 1e-16 relative).

``error_model="numpy"``: a division by zero gives IEEE inf or NaN, as in numpy, instead of raising
``ZeroDivisionError``.  The check that numba's default (``"python"``) model puts in front of every
division is a branch inside the loops over the members, which keeps LLVM from vectorising them.
The divisors (``dt``, ``dt^2``, ``r`` where ``r > r_c``, ``1 + a3 w^2``,
``h``) are never zero, the Newton denominator of :func:`bit_newton` only by accident; an inf or NaN
then reaches :meth:`CentralDifference.blown_up`, as in the numpy path.

Layout: nodal and Gauss-point arrays are ``(rows, B)``, the batch axis last and contiguous, so
the inner loops run over the members (SIMD) and the projections are plain GEMMs
(``P_rows @ x.T`` forward, ``F.T @ P_rows`` back).

cos and sin at the Gauss points: the torsion angle is linear across an element (``N_phi``), so
``psi_g = psi_a + N_b(g) (phi_b - phi_a)``.  ``(cos, sin)`` of the first node of a run of adjacent
eccentric elements comes from libm, every other point by rotating it by the small increment
``N_b(g) (phi_b - phi_a)``, whose cos and sin are Taylor polynomials exact to round-off for
``|y| <= SMALL_ANGLE`` (the neglected terms are below 3e-18); an element with a larger twist for
a member falls back to libm for that member and element
(per member: no member's numbers depend on another's).  The rotations add round-off along the BHA
(at most ~1e-14 after 200 elements), far below the tests' 1e-10.
"""

from __future__ import annotations

import math

import numpy as np

from ._numba import jit as _jit

SMALL_ANGLE = 0.25

_S3, _S5, _S7, _S9, _S11 = -1.0 / 6.0, 1.0 / 120.0, -1.0 / 5040.0, 1.0 / 362880.0, -1.0 / 39916800.0
_C2, _C4, _C6, _C8, _C10, _C12 = -0.5, 1.0 / 24.0, -1.0 / 720.0, 1.0 / 40320.0, -1.0 / 3628800.0, 1.0 / 479001600.0


@_jit(inline="always")
def _sin_small(y):
    y2 = y * y
    return y + y * y2 * (_S3 + y2 * (_S5 + y2 * (_S7 + y2 * (_S9 + y2 * _S11))))


@_jit(inline="always")
def _cos_small(y):
    y2 = y * y
    return 1.0 + y2 * (_C2 + y2 * (_C4 + y2 * (_C6 + y2 * (_C8 + y2 * (_C10 + y2 * _C12)))))


@_jit()
def scan_nodes(Uy, Uz, n_lat, inv_rc2, threshold, m2, near):
    """``m2[b] = max_i (v^2 + w^2) / r_c^2`` over the nodes (NaN propagates, as ``np.max``);
    ``near[i]``: some member has ``(r / r_c)^2 > threshold`` at node ``i``.  Returns whether any node is near."""
    B = Uy.shape[1]
    for b in range(B):
        m2[b] = -np.inf
    any_near = False
    for i in range(n_lat):
        k = inv_rc2[i]
        hit = False
        for b in range(B):
            v = Uy[i, b]
            w = Uz[i, b]
            q = (v * v + w * w) * k
            mb = m2[b]
            m2[b] = q if (q > mb or q != q or mb != mb) else mb
            hit |= q > threshold
        near[i] = hit
        any_near |= hit
    return any_near


@_jit(inline="always")
def _scatter(F, rows, coef, G, n_rows, n_g, B):
    """``F[rows[j]] += sum_g coef[g, j] G[g]`` for one element: Gauss-point forces ``G`` onto the rows of
    one lateral family (the weighted ``N^T`` of the element), member by member."""
    for j in range(n_rows):
        row = F[rows[j]]
        for g in range(n_g):
            c_, f = coef[g, j], G[g]
            for b in range(B):
                row[b] += c_ * f[b]


@_jit()
def unbalance(first, dt, theta, Omega, lo, lateral, twist, elements, forces, scratch):
    """Unbalance forces of the eccentric elements (Eqs. 3.40-3.41, 3.44) onto the nodal rows.

    The operands come in five tuples (numba unpacks them at compile time, so the loops are those of
    separate arguments):

    * ``lateral = (Uy, Uy1, Uy2, Ay, Uz, Uz1, Uz2, Az)``: ``U*``, ``U*1``, ``U*2`` (rows + 1, B) the
      projections of this step and the two before (the last row is a zero row standing for constrained
      DOF); ``A*`` receives the accelerations ``((U - U1) - (U1 - U2)) / dt^2`` (rows ``lo`` on);
    * ``twist = (Ph, Ph1, dPh1, dPh)``: ``Ph*`` the torsion angle at every node (the last row: zero),
      ``dPh1`` its previous increments; ``dPh`` receives this step's increments (the rows ``el_a[0]`` to
      ``el_b[-1]``);
    * ``elements = (el_a, el_b, cont, na, nb, iy, cy, iz, cz, scale, cph, sph)``: element ``k`` has the
      nodes ``el_a[k]``, ``el_b[k]`` (rows of ``Ph``), the torsion weights ``na[k, g]``, ``nb[k, g]`` at its
      Gauss points, lateral shape-function rows ``iy[k, j]`` with coefficients ``cy[k, g, j]`` (``iz``,
      ``cz`` for w), weights ``scale[k, g] = rho A e h w_g``, the phase ``(cos, sin)(alpha_0)`` in ``cph``,
      ``sph``; ``cont[k]``: node a is node b of element ``k - 1``;
    * ``forces = (Fy, Fz, Fph)``: written from zero, ``Fy``, ``Fz`` rows ``lo`` on, ``Fph`` every row;
    * ``scratch = (ca, sa, dd, big, work, FV, FW, FP)``: ``ca``, ``sa``, ``dd``, ``big`` (B,), ``work``
      (4, B), ``FV``, ``FW``, ``FP`` (n_g, B).
    """
    Uy, Uy1, Uy2, Ay, Uz, Uz1, Uz2, Az = lateral
    Ph, Ph1, dPh1, dPh = twist
    el_a, el_b, cont, na, nb, iy, cy, iz, cz, scale, cph, sph = elements
    Fy, Fz, Fph = forces
    ca, sa, dd, big, work, FV, FW, FP = scratch
    nr, B = Uy.shape
    dt2 = dt * dt
    for U, U1, U2, A, F in ((Uy, Uy1, Uy2, Ay, Fy), (Uz, Uz1, Uz2, Az, Fz)):  # one family a loop: vectorised
        for r in range(lo, nr):
            u, u1, u2, acc, f = U[r], U1[r], U2[r], A[r], F[r]
            for b in range(B):
                acc[b] = 0.0 if first else ((u[b] - u1[b]) - (u1[b] - u2[b])) / dt2
                f[b] = 0.0
    Fph[:] = 0.0
    for r in range(el_a[0], el_b[-1] + 1):
        for b in range(B):
            dPh[r, b] = Ph[r, b] - Ph1[r, b]
    n_el, n_g = na.shape
    n_y, n_z = iy.shape[1], iz.shape[1]
    live = 0.0 if first else 1.0  # no previous acceleration at the first step
    cg, sg = work[0], work[1]
    for k in range(n_el):
        a = el_a[k]
        e = el_b[k]
        pa, pe = Ph[a], Ph[e]
        n_big = 0  # members whose twist across the element is beyond the polynomials (or NaN)
        for b in range(B):
            d = pe[b] - pa[b]
            dd[b] = d
            big[b] = not (abs(d) <= SMALL_ANGLE)
            n_big += big[b]
        if not cont[k]:
            for b in range(B):
                x = pa[b] + theta[b]
                ca[b] = math.cos(x)
                sa[b] = math.sin(x)
        cp, sp = cph[k], sph[k]
        da, de, da1, de1 = dPh[a], dPh[e], dPh1[a], dPh1[e]
        for g in range(n_g):
            wa, wb, w = na[k, g], nb[k, g], scale[k, g]
            for b in range(B):
                y = wb * dd[b]
                sy = _sin_small(y)
                cyy = _cos_small(y)
                c0 = ca[b] * cyy - sa[b] * sy
                s0 = sa[b] * cyy + ca[b] * sy
                cg[b] = c0 * cp - s0 * sp
                sg[b] = s0 * cp + c0 * sp
            for b in range(B if n_big else 0):  # per member, so no member depends on another
                if big[b]:
                    y = wb * dd[b]
                    sy = math.sin(y)
                    cyy = math.cos(y)
                    c0 = ca[b] * cyy - sa[b] * sy
                    s0 = sa[b] * cyy + ca[b] * sy
                    cg[b] = c0 * cp - s0 * sp
                    sg[b] = s0 * cp + c0 * sp
            vdd = work[2]
            wdd = work[3]
            vdd[:] = 0.0
            wdd[:] = 0.0
            for j in range(n_y):
                c_, row = cy[k, g, j], Ay[iy[k, j]]
                for b in range(B):
                    vdd[b] += c_ * row[b]
            for j in range(n_z):
                c_, row = cz[k, g, j], Az[iz[k, j]]
                for b in range(B):
                    wdd[b] += c_ * row[b]
            fv, fw, fp = FV[g], FW[g], FP[g]
            wab = wa + wb
            for b in range(B):
                c = cg[b]
                s = sg[b]
                phid = (wa * da[b] + wb * de[b]) / dt + Omega[b] * wab
                phidd = (wa * (da[b] - da1[b]) + wb * (de[b] - de1[b])) / dt2 * live
                cen = phid * phid * w
                tan = phidd * w
                fv[b] = cen * c + tan * s
                fw[b] = cen * s - tan * c
                fp[b] = (vdd[b] * s - wdd[b] * c) * w
        _scatter(Fy, iy[k], cy[k], FV, n_y, n_g, B)
        _scatter(Fz, iz[k], cz[k], FW, n_z, n_g, B)
        ra, re_ = Fph[a], Fph[e]
        for g in range(n_g):
            wa, wb, f = na[k, g], nb[k, g], FP[g]
            for b in range(B):
                ra[b] += wa * f[b]
            for b in range(B):
                re_[b] += wb * f[b]
        # (cos, sin) at node b: the start of the next element
        if k + 1 < n_el and cont[k + 1]:
            for b in range(B):
                sy = _sin_small(dd[b])
                cyy = _cos_small(dd[b])
                c0 = ca[b] * cyy - sa[b] * sy
                s0 = sa[b] * cyy + ca[b] * sy
                ca[b] = c0
                sa[b] = s0
            for b in range(B if n_big else 0):
                if big[b]:
                    x = pe[b] + theta[b]
                    ca[b] = math.cos(x)
                    sa[b] = math.sin(x)


@_jit()
def contact(cols, tcols, Uy, Uy1, Uz, Uz1, Ph, Ph1, dt, theta, Omega, rc, Ro, node_e, node_phase, mass_centre,
            stiffness, friction, regularisation, Fy, Fz, Fph, touch):
    """Wall contact at the nodal rows ``cols`` (torsion rows ``tcols``) (Eqs. 3.55-3.63, :func:`drillstring.forces.wall_contact`),
    added to the nodal rows ``Fy``, ``Fz``, ``Fph``; ``touch[b, j]``: member ``b`` touches at ``cols[j]``."""
    B = Uy.shape[1]
    for j in range(cols.size):
        i = cols[j]
        it = tcols[j]
        r_c, R = rc[i], Ro[i]
        for b in range(B):
            v = Uy[i, b]
            w = Uz[i, b]
            r = math.hypot(v, w)
            t = r > r_c
            touch[b, j] = t
            if not t:
                continue
            vd = (v - Uy1[i, b]) / dt
            wd = (w - Uz1[i, b]) / dt
            phi = Ph[it, b]
            phid = (phi - Ph1[it, b]) / dt + Omega[b]
            normal = stiffness * (r - r_c)
            ny = v / r
            nz = w / r
            r_thetadot = (v * wd - w * vd) / r
            slip = R * phid + r_thetadot
            mu_n = friction * normal * math.tanh(regularisation * slip)
            fy = -normal * ny + mu_n * nz
            fz = -normal * nz - mu_n * ny
            if mass_centre:
                psi = (phi + theta[b]) + node_phase[i]
                ey = node_e[i] * math.cos(psi)
                ez = node_e[i] * math.sin(psi)
            else:
                ey = 0.0
                ez = 0.0
            by = R * ny - ey
            bz = R * nz - ez
            Fy[i, b] += fy
            Fz[i, b] += fz
            Fph[it, b] += by * fz - bz * fy


@_jit()
def update_diag(x, x_prev, G, om2, ainv, dt, out):
    """``out = x_prev + A^-1 (dt^2 (G - K x) + 2 (x - x_prev))`` with diagonal ``K`` (``om2``, (n,)) and
    ``A^-1`` (``ainv``, (B, n)): the step of :meth:`CentralDifference.step` for M = I."""
    B, n = x.shape
    dt2 = dt * dt
    for b in range(B):
        for i in range(n):
            xi = x[b, i]
            xp = x_prev[b, i]
            out[b, i] = xp + (dt2 * (G[b, i] - xi * om2[i]) + 2.0 * (xi - xp)) * ainv[b, i]


@_jit(inline="always")
def _bit_torque(wob_a0, w, a1, a2, a3):
    return wob_a0 * (math.tanh(a1 * w) + a2 * w / (1.0 + a3 * w * w))


@_jit()
def bit_newton(xt, xt_prev, e_bit, g_bit, gamma, Omega, dt, wob_a0, a1, a2, a3, wbit):
    """Implicit bit torque at the centred bit speed (scalar Newton per member, as
    :meth:`CentralDifference.step`): corrects ``xt`` (x_{n+1} of torsion) in place, writes ``wbit``."""
    B, n = xt.shape
    for b in range(B):
        s_star = 0.0
        s_prev = 0.0
        for i in range(n):
            s_star += xt[b, i] * e_bit[i]
            s_prev += xt_prev[b, i] * e_bit[i]
        dt2g = dt * dt * gamma[b]
        s = s_star
        for _ in range(6):
            w = (s - s_prev) / (2 * dt) + Omega[b]
            h = 1e-6 * max(1.0, abs(w))
            T = _bit_torque(wob_a0, w, a1, a2, a3)
            dT = (_bit_torque(wob_a0, w + h, a1, a2, a3) - T) / h
            res = s - s_star + dt2g * T
            update = res / (1.0 + dt2g * dT / (2 * dt))
            s = s - update
            if update == 0.0:  # converged exactly: further iterations repeat this one
                break
        w = (s - s_prev) / (2 * dt) + Omega[b]
        wbit[b] = w
        T = _bit_torque(wob_a0, w, a1, a2, a3)
        c = dt * dt * T
        for i in range(n):
            xt[b, i] = xt[b, i] - c * g_bit[b, i]


@_jit()
def pair_rhs(xy, xy_prev, Gy, xz, xz_prev, Gz, om2, dt, R):
    """Right-hand sides of y and z sharing a per-member dense ``A^-1`` (random modal damping, M = I,
    diagonal K): ``R[b, 0] = dt^2 (G_y - K x_y) + 2 (x_y - x_y,prev)``, ``R[b, 1]`` the same for z.
    ``R`` is (B, 2, n), so that ``R @ A^-T`` is one small GEMM per member (:meth:`CentralDifference.step`)."""
    B, n = xy.shape
    dt2 = dt * dt
    for b in range(B):
        for i in range(n):
            R[b, 0, i] = dt2 * (Gy[b, i] - xy[b, i] * om2[i]) + 2.0 * (xy[b, i] - xy_prev[b, i])
            R[b, 1, i] = dt2 * (Gz[b, i] - xz[b, i] * om2[i]) + 2.0 * (xz[b, i] - xz_prev[b, i])


@_jit()
def pair_finish(xy_prev, xz_prev, D, out_y, out_z):
    """``out = x_prev + D``, ``D`` (B, 2, n) the products ``R A^-T = (A^-1 R^T)^T`` of y and z, per member."""
    B, n = xy_prev.shape
    for b in range(B):
        for i in range(n):
            out_y[b, i] = xy_prev[b, i] + D[b, 0, i]
            out_z[b, i] = xz_prev[b, i] + D[b, 1, i]


@_jit()
def update_banded(x, x_prev, G, Kb, Mb, Lb, dt, r, out):
    """``out = x_prev + A^-1 (dt^2 (G - K x) + 2 M (x - x_prev))`` with symmetric banded ``K``, ``M``
    and the Cholesky factor ``L`` of ``A = M + dt/2 C`` (proportional damping): the step of
    :meth:`CentralDifference.step` for a full model, in one pass per member (right-hand side, then the
    two triangular solves).  Storage: LAPACK's lower band, ``Kb[k, j] = K[j + k, j]`` (``k = 0..p``);
    ``r`` is (n,) scratch."""
    B, n = x.shape
    p = Kb.shape[0] - 1
    dt2 = dt * dt
    for b in range(B):
        for i in range(n):
            kx = Kb[0, i] * x[b, i]
            md = Mb[0, i] * (x[b, i] - x_prev[b, i])
            for k in range(1, p + 1):
                j = i - k
                if j >= 0:  # K[i, i-k] = Kb[k, i-k]
                    kx += Kb[k, j] * x[b, j]
                    md += Mb[k, j] * (x[b, j] - x_prev[b, j])
                j = i + k
                if j < n:  # K[i, i+k] = Kb[k, i]
                    kx += Kb[k, i] * x[b, j]
                    md += Mb[k, i] * (x[b, j] - x_prev[b, j])
            r[i] = dt2 * (G[b, i] - kx) + 2.0 * md
        for i in range(n):  # L y = r
            s = r[i]
            for k in range(1, min(p, i) + 1):
                s -= Lb[k, i - k] * r[i - k]
            r[i] = s / Lb[0, i]
        for i in range(n - 1, -1, -1):  # L^T d = y
            s = r[i]
            for k in range(1, min(p, n - 1 - i) + 1):
                s -= Lb[k, i] * r[i + k]
            r[i] = s / Lb[0, i]
        for i in range(n):
            out[b, i] = x_prev[b, i] + r[i]


@_jit()
def sym_pair_product(Ap, R, D):
    """``D[b, k] = A_b R[b, k]`` (k = 0, 1: y and z) for symmetric ``A_b`` given by their upper triangles,
    packed by rows (``Ap[b]``: row i holds ``A[i, i:]``): each member's matrix read once a step, half of
    what a GEMM with the full matrix reads.  The dot products of the rows run in four partial sums
    (a fixed order: the result does not depend on the batch or the machine's vector width)."""
    B, K, n = R.shape
    for b in range(B):
        for i in range(n):
            D[b, 0, i] = 0.0
            D[b, 1, i] = 0.0
        off = 0
        for i in range(n):
            r0 = R[b, 0, i]
            r1 = R[b, 1, i]
            a = Ap[b, off]
            s0a = a * r0
            s1a = a * r1
            s0b = s1b = s0c = s1c = s0d = s1d = 0.0
            j = i + 1
            o = off - i
            while j + 3 < n:
                a0 = Ap[b, o + j]
                a1 = Ap[b, o + j + 1]
                a2 = Ap[b, o + j + 2]
                a3 = Ap[b, o + j + 3]
                s0a += a0 * R[b, 0, j]
                s0b += a1 * R[b, 0, j + 1]
                s0c += a2 * R[b, 0, j + 2]
                s0d += a3 * R[b, 0, j + 3]
                s1a += a0 * R[b, 1, j]
                s1b += a1 * R[b, 1, j + 1]
                s1c += a2 * R[b, 1, j + 2]
                s1d += a3 * R[b, 1, j + 3]
                D[b, 0, j] += a0 * r0
                D[b, 0, j + 1] += a1 * r0
                D[b, 0, j + 2] += a2 * r0
                D[b, 0, j + 3] += a3 * r0
                D[b, 1, j] += a0 * r1
                D[b, 1, j + 1] += a1 * r1
                D[b, 1, j + 2] += a2 * r1
                D[b, 1, j + 3] += a3 * r1
                j += 4
            while j < n:
                a0 = Ap[b, o + j]
                s0a += a0 * R[b, 0, j]
                s1a += a0 * R[b, 1, j]
                D[b, 0, j] += a0 * r0
                D[b, 1, j] += a0 * r1
                j += 1
            D[b, 0, i] += (s0a + s0b) + (s0c + s0d)
            D[b, 1, i] += (s1a + s1b) + (s1c + s1d)
            off += n - i
