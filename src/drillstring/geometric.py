"""Geometric (torsion-bending and gyroscopic) nonlinear generalized forces of the complete model.

The right-hand side of Eq. 3.37 contains, besides the unbalance terms, three
nonlinear generalized forces: the stiffness part ``f_K`` (Eq. 3.43), the
gyroscopic part ``f_G`` (Eq. 3.42) and the nonlinear-mass part ``f_M`` (first
part of Eq. 3.44).  The printed equations contain index and sign typos
(docs/model_notes.md row 4), so they are *not* transcribed here; they are derived with
sympy from the energies by Lagrange's equations.

Energies (per unit length; the bending angles are those of App. B,
``phi_y = w'`` and ``phi_z = v'``, Eqs. B.11-B.12; flipping both signs as Eq. 3.1
does leaves every product below unchanged):

* nonlinear strain energy, the coupling part of Eqs. 3.14-3.16 inserted in
  Eq. 3.10::

      u_NL = E I_xx phi' [(v'' w' - w'' v') cos(phi) - (v'' v' + w'' w') sin(phi)]
           + G I_xx phi' (phi_z phi_y' - phi_y phi_z')

  with ``phi`` the *absolute* torsion angle (rigid top-drive rotation included);
* nonlinear kinetic energy, the gyroscopic part of Eq. 3.24 with the factor 1/2
  of Eq. 3.8 (docs/model_notes.md row 3), ``(phi_z_dot phi_y)^2`` dropped as in the text::

      t_NL = 1/2 rho I_p (2 phi_dot phi_z_dot phi_y)

  The unbalance (eccentricity) terms of Eqs. 3.24/3.40-3.44 are handled elsewhere.

With ``q`` the nodal DOF and every field ``f = N_f q`` (App. B), Lagrange's
equations ``d/dt dT/dq_dot - dT/dq + dU/dq = ...`` give, moved to the right-hand
side of ``M q'' + K q = f_in`` (Eq. 3.45)::

    f_K = - int sum_f N_f^T  du_NL/df                         dx
    f_M = - int sum_f N_f^T [d/dt dt_NL/df_dot - dt_NL/df]_(terms with f'')   dx
    f_G = - int sum_f N_f^T [d/dt dt_NL/df_dot - dt_NL/df]_(velocity products) dx

The derivation (:func:`force_densities`) runs once;
``python -m drillstring.geometric`` (or :func:`write_generated`) writes the numeric
code to ``_generated_geometric.py``.  At run time :class:`GeometricNonlinearity`
imports only that file, numpy and :mod:`drillstring.shape`: the element integrals are evaluated by
Gauss-Legendre quadrature (:func:`drillstring.shape.gauss_legendre_unit`), vectorised over the batch
and the elements.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .shape import gauss_legendre_unit

try:
    from . import _generated_geometric as gen
except ImportError:  # pragma: no cover - only while bootstrapping: python -m drillstring.geometric
    gen = None

__all__ = ["GeometricNonlinearity", "N_GAUSS", "force_densities", "generated_source", "write_generated"]

GENERATED = Path(__file__).with_name("_generated_geometric.py")

#: Gauss-Legendre points per element.  The polynomial parts of the integrands
#: have degree <= 5 in eta (e.g. N_phi (deg 1) * v_xtt (deg 2) * w_x (deg 2) in f_M,
#: or phi_t (1) * v_xt (2) * w_x (2) in T_NL), and n points integrate degree 2n - 1
#: exactly, so 3 points would do for them.  The strain energy also carries
#: cos(phi(x)), sin(phi(x)) with phi linear in the element; 5 points (exact to degree
#: 9) leave four orders of its Taylor series integrated exactly, i.e. a relative
#: error ~ (twist per element)^5 / 120, negligible even at 0.5 rad per element.
N_GAUSS = 5

DOF_PER_NODE = 5

#: Spatial fields a density may depend on, with their shape-function rows (App. B).
SPATIAL_FIELDS = ("v", "w", "phi", "v_x", "w_x", "phi_x", "v_xx", "w_xx")

PARAMETERS = {
    "EI": "E I_xx, bending stiffness (N m^2)",
    "GI": "G I_xx, the shear modulus times I_xx of Eq. 3.15 (N m^2)",
    "rhoJ": "rho I_p, polar mass moment of inertia per unit length (kg m)",
}


def _rate_name(field: str, order: int) -> str:
    """Name of the ``order``-th time derivative of a field: ``phi_t``, ``v_xt``, ``v_xtt``."""
    if order == 0:
        return field
    return field + ("" if "_" in field else "_") + "t" * order


# --------------------------------------------------------------------------- derivation (build time)
def energy_densities():
    """Symbolic energy densities per unit length.

    Returns
    -------
    u, t_nl : sympy expressions
        Nonlinear strain energy density (Eqs. 3.14-3.16, J/m) and gyroscopic kinetic
        energy density (Eq. 3.24 with the 1/2 of Eq. 3.8, J/m), in terms of the
        functions of time ``fields[name](t)``.
    fields : dict
        ``name -> sympy function of t`` for the names of :data:`SPATIAL_FIELDS`.
    t : sympy.Symbol
        Time.
    """
    import sympy as sp

    t = sp.Symbol("t", real=True)
    EI, GI, rhoJ = (sp.Symbol(name, real=True) for name in PARAMETERS)
    f = {name: sp.Function(name, real=True)(t) for name in SPATIAL_FIELDS}
    v_x, w_x, v_xx, w_xx, phi, phi_x = f["v_x"], f["w_x"], f["v_xx"], f["w_xx"], f["phi"], f["phi_x"]
    # Bending angles of App. B (Eqs. B.11-B.12): N_phiy = N_w', N_phiz = N_v'.
    phi_y, phi_z = w_x, v_x
    phi_y_x, phi_z_x = w_xx, v_xx
    u = EI * phi_x * ((v_xx * w_x - w_xx * v_x) * sp.cos(phi) - (v_xx * v_x + w_xx * w_x) * sp.sin(phi)) + GI * phi_x * (
        phi_z * phi_y_x - phi_y * phi_z_x
    )
    t_nl = sp.Rational(1, 2) * rhoJ * (2 * phi.diff(t) * phi_z.diff(t) * phi_y)
    return u, t_nl, f, t


def force_densities():
    """Partial derivatives of the energy densities with respect to the fields.

    Returns
    -------
    dict
        ``'strain_energy'`` and ``'kinetic_energy'``: the densities (J/m);
        ``'stiffness'``: ``{field: du/dfield}``; ``'mass'`` and ``'gyroscopic'``:
        ``{field: [d/dt dt/dfield_dot - dt/dfield]}`` split into the terms linear in
        the accelerations and the velocity products.  Every expression is in plain
        symbols (``phi``, ``v_xt``, ``v_xtt`` ... see :func:`_rate_name`).  Zero
        entries are left out.  The generalized force of DOF i is
        ``-int sum_f N_f,i * entry_f dx``.
    """
    import sympy as sp

    u, t_nl, f, t = energy_densities()
    plain = {}
    for name, fn in f.items():
        # Highest derivative first: xreplace matches whole sub-trees top-down anyway,
        # the order only keeps the mapping readable.
        plain[fn.diff(t, 2)] = sp.Symbol(_rate_name(name, 2), real=True)
        plain[fn.diff(t)] = sp.Symbol(_rate_name(name, 1), real=True)
        plain[fn] = sp.Symbol(name, real=True)
    accelerations = [sp.Symbol(_rate_name(name, 2), real=True) for name in f]

    stiffness, mass, gyroscopic = {}, {}, {}
    for name, fn in f.items():
        du = sp.expand(sp.diff(u, fn).xreplace(plain))
        if du != 0:
            stiffness[name] = du
        lagrange = sp.expand((sp.diff(sp.diff(t_nl, fn.diff(t)), t) - sp.diff(t_nl, fn)).xreplace(plain))
        inertial = sp.expand(sum(a * sp.diff(lagrange, a) for a in accelerations))
        if any(sp.diff(lagrange, a, 2) != 0 for a in accelerations):  # pragma: no cover - guards the split
            raise ValueError(f"Lagrange term of {name} is not linear in the accelerations")
        velocity = sp.expand(lagrange - inertial)
        if inertial != 0:
            mass[name] = inertial
        if velocity != 0:
            gyroscopic[name] = velocity
    return {
        "strain_energy": sp.expand(u.xreplace(plain)),
        "kinetic_energy": sp.expand(t_nl.xreplace(plain)),
        "stiffness": stiffness,
        "mass": mass,
        "gyroscopic": gyroscopic,
    }


def _field_shape_rows():
    """Shape-function rows (1 x 10) of the spatial fields, from App. B (``symbolic``)."""
    from .symbolic import d_dx, shape_functions

    Nv, Nw, Nphi = shape_functions()
    return {
        "v": Nv,
        "w": Nw,
        "phi": Nphi,
        "v_x": d_dx(Nv),
        "w_x": d_dx(Nw),
        "phi_x": d_dx(Nphi),
        "v_xx": d_dx(Nv, 2),
        "w_xx": d_dx(Nw, 2),
    }


def _arguments(exprs, fields_in_use):
    """Sorted argument names of a group of expressions: parameters first, then quantities."""
    names = sorted({s.name for e in exprs for s in e.free_symbols})
    params = [p for p in PARAMETERS if p in names]
    quantities = [n for n in names if n not in PARAMETERS]
    unknown = [n for n in quantities if n not in _all_quantity_names(fields_in_use)]
    if unknown:  # pragma: no cover - would mean a symbol that is neither parameter nor field
        raise ValueError(f"unexpected symbols {unknown}")
    return params + quantities


def _all_quantity_names(fields):
    return {_rate_name(f, k) for f in fields for k in range(3)}


def _compact(expr):
    """Fewer numeric operations: group by cos/sin of phi and pull out common factors."""
    import sympy as sp

    trig = sorted(expr.atoms(sp.cos, sp.sin), key=sp.default_sort_key)
    return sp.factor_terms(sp.collect(sp.expand(expr), trig)) if trig else sp.factor_terms(expr)


def _function_source(name, doc, exprs, args, as_dict):
    """Python source of one numeric function, with common subexpressions hoisted."""
    import sympy as sp
    from sympy.printing.numpy import NumPyPrinter

    printer = NumPyPrinter()
    keys = list(exprs) if as_dict else None
    values = list(exprs.values()) if as_dict else [exprs]
    replacements, reduced = sp.cse([_compact(e) for e in values], symbols=sp.numbered_symbols("c"))
    lines = [f"def {name}({', '.join(args)}):", f'    """{doc}"""']
    for sym, sub in replacements:
        lines.append(f"    {sym} = {printer.doprint(sub)}")
    if as_dict:
        lines.append("    return {")
        for key, e in zip(keys, reduced):
            lines.append(f'        "{key}": {printer.doprint(e)},')
        lines.append("    }")
    else:
        lines.append(f"    return {printer.doprint(reduced[0])}")
    return "\n".join(lines)


def _shape_source(rows, fields):
    from sympy.printing.numpy import NumPyPrinter

    printer = NumPyPrinter()
    lines = [
        "def field_shape_functions(eta, L):",
        '    """Rows N_f(eta) of the fields in FIELDS (App. B), shape (..., len(FIELDS), 10).',
        "",
        "    eta in [0, 1] is the position in the element, L the element length (m).",
        '    """',
        "    eta, L = numpy.broadcast_arrays(numpy.asarray(eta, dtype=float), numpy.asarray(L, dtype=float))",
        f"    out = numpy.zeros(eta.shape + ({len(fields)}, 10))",
    ]
    for k, f in enumerate(fields):
        for i in range(10):
            e = rows[f][0, i]
            if e != 0:
                lines.append(f"    out[..., {k}, {i}] = {printer.doprint(e)}")
    lines.append("    return out")
    return "\n".join(lines)


def _point_source(d, fields, origin):
    """Source of ``point_densities``: the summed densities of f_K + f_G + f_M per field at one point, in
    scalars and :mod:`math` only, so that :mod:`drillstring._geometric_kernel` can compile it into its element loop."""
    import sympy as sp
    from sympy.printing.pycode import PythonCodePrinter

    printer = PythonCodePrinter({"standard": "python3"})
    groups = ("stiffness", "mass", "gyroscopic")
    total = [sp.expand(sum((d[g].get(f, sp.Integer(0)) for g in groups), sp.Integer(0))) for f in fields]
    replacements, reduced = sp.cse([_compact(e) for e in total], symbols=sp.numbered_symbols("c"))
    used = sorted({s.name for e in total for s in e.free_symbols} - set(PARAMETERS))
    lines = [
        "def point_densities(EI, GI, rhoJ, F0, F1, F2, out):",
        '    """f_K + f_G + f_M densities of the fields in FIELDS at one point (scalars; math only).',
        "",
        "    F0, F1, F2: the fields (FIELDS order) and their first and second time derivatives there;",
        "    out[j] receives the density conjugate to FIELDS[j]; the force is -int N_f^T out_f dx.",
        '    """',
    ]
    for name in used:
        field, k = origin[name]
        lines.append(f"    {name} = F{k}[{fields.index(field)}]")
    for sym, sub in replacements:
        lines.append(f"    {sym} = {printer.doprint(sub)}")
    for j, e in enumerate(reduced):
        lines.append(f"    out[{j}] = {printer.doprint(e)}")
    return "\n".join(lines)


def generated_source() -> str:
    """Python source of ``_generated_geometric.py`` (deterministic text)."""
    d = force_densities()
    groups = ("stiffness", "mass", "gyroscopic")
    exprs = [d["strain_energy"], d["kinetic_energy"]] + [e for g in groups for e in d[g].values()]
    used = {s.name for e in exprs for s in e.free_symbols} - set(PARAMETERS)
    # Spatial fields whose shape functions are needed: those a force is conjugate to
    # and those whose values (or rates) enter an expression.
    conjugate = {f for g in groups for f in d[g]}
    fields = [f for f in SPATIAL_FIELDS if f in conjugate or any(_rate_name(f, k) in used for k in range(3))]
    origin = {_rate_name(f, k): (f, k) for f in fields for k in range(3)}
    rows = _field_shape_rows()

    functions = [
        ("strain_energy_density", "Nonlinear strain energy density u_NL (J/m), Eqs. 3.14-3.16.", d["strain_energy"], False),
        ("kinetic_energy_density", "Gyroscopic kinetic energy density t_NL (J/m), Eq. 3.24 with the 1/2 of Eq. 3.8.",
         d["kinetic_energy"], False),
        ("stiffness_densities", "du_NL/d(field) for each field; f_K = -int N_f^T (.) dx.", d["stiffness"], True),
        ("mass_densities", "Acceleration terms of d/dt dt_NL/d(field_dot) - dt_NL/d(field); f_M = -int N_f^T (.) dx.",
         d["mass"], True),
        ("gyroscopic_densities", "Velocity-product terms of d/dt dt_NL/d(field_dot) - dt_NL/d(field); "
         "f_G = -int N_f^T (.) dx.", d["gyroscopic"], True),
    ]
    signatures = {}
    bodies = [_shape_source(rows, fields)]
    for name, doc, exprs, as_dict in functions:
        args = _arguments(list(exprs.values()) if as_dict else [exprs], fields)
        signatures[name] = tuple(args)
        bodies.append(_function_source(name, doc, exprs, args, as_dict))
    bodies.append(_point_source(d, fields, origin))

    quantity_table = "\n".join(f'    "{n}": ("{origin[n][0]}", {origin[n][1]}),' for n in sorted(used))
    arg_table = "\n".join(f'    "{name}": {args!r},' for name, args in signatures.items())
    header = (
        '"""Geometric nonlinear densities generated by ``python -m drillstring.geometric``. Do not edit.\n\n'
        "Derived with sympy from the energies of Eqs. 3.14-3.16 and 3.24 (see drillstring.geometric).\n"
        "Parameters (arrays over elements, SI): EI = E*I_xx, GI = G*I_xx, rhoJ = rho*I_p.\n"
        "Quantities: a field name (phi, v_x = v', w_xx = w'', ...) followed by t / tt for its first /\n"
        'second time derivative (phi_t, v_xt, v_xtt).  Angles in rad, lengths in m, time in s."""\n\n'
        "import math\n\nimport numpy\n\n"
        f"FIELDS = {tuple(fields)!r}\n\n"
        "# quantity -> (field, order of the time derivative)\n"
        f"QUANTITIES = {{\n{quantity_table}\n}}\n\n"
        "# argument names of each density function\n"
        f"ARGUMENTS = {{\n{arg_table}\n}}\n\n\n"
    )
    return header + "\n\n\n".join(bodies) + "\n"


def write_generated(path: Path = GENERATED) -> Path:
    """Write :func:`generated_source` to ``path`` atomically and return the path."""
    path = Path(path)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(generated_source())
    tmp.replace(path)
    return path


# --------------------------------------------------------------------------- numeric evaluation (run time)
class GeometricNonlinearity:
    """Nonlinear generalized forces f_K, f_G, f_M of Eq. 3.37 for one drill string.

    Parameters
    ----------
    model : drillstring.fem.DrillString
        Mesh and section properties.  Only E I_xx, G I_xx, rho I_p and the element
        lengths are used (the forces do not depend on the weight on bit).
    n_gauss : int
        Gauss-Legendre points per element (default :data:`N_GAUSS`).

    Notes
    -----
    Every method takes the state on *all* ``n_all = 5 * n_nodes`` DOF, constrained
    ones included, in the layout of :mod:`drillstring.fem` (per node
    ``[v, w, phi, theta_z, theta_y]`` with ``theta_z = v'`` and ``theta_y = -w'``),
    with absolute torsion angles (the rigid rotation of the top drive included):
    m for v, w and rad for phi, theta.  Arrays have a leading batch axis,
    ``(B, n_all)``; a 1-D ``(n_all,)`` state gives a 1-D result.  Generalized
    forces are conjugate to the DOF: N on v, w and N m on phi, theta.
    """

    def __init__(self, model, n_gauss: int = N_GAUSS):
        if gen is None:  # pragma: no cover
            raise ImportError("drillstring/_generated_geometric.py is missing: run python -m drillstring.geometric")
        n_gauss = int(n_gauss)
        if n_gauss < 3:
            raise ValueError(f"n_gauss = {n_gauss}: must be >= 3 (the integrands have polynomial degree 5)")
        p, ep, length = model.params, model.element_properties, np.asarray(model.mesh.length, dtype=float)
        self.n_nodes = int(model.mesh.n_nodes)
        self.n_elements = int(model.mesh.n_elements)
        self.n_all = DOF_PER_NODE * self.n_nodes
        self.length = length
        # Parameters shaped (element, 1, 1) to broadcast against (element, gauss, batch).
        column = (-1, 1, 1)
        self.parameters = {
            "EI": (p.youngs_modulus * ep["Ixx"]).reshape(column),
            "GI": (p.shear_modulus * ep["Ixx"]).reshape(column),
            "rhoJ": (p.density * ep["Ip"]).reshape(column),
        }
        eta, w = gauss_legendre_unit(n_gauss)
        self.n_gauss = n_gauss
        # dx = L d(eta), (element, gauss); L (w / 2) is (L / 2) w to the bit: halving is exact
        self.weights = length[:, None] * w[None, :]
        self.shape = gen.field_shape_functions(eta[None, :], length[:, None])  # (element, gauss, field, 10)
        self._field_index = {f: k for k, f in enumerate(gen.FIELDS)}
        nf = len(gen.FIELDS)
        # N as (field, element, gauss, 10): fields = N @ q_e broadcasts over the fields and
        # returns contiguous (field, element, gauss, batch) arrays, which keeps the
        # generated element-wise expressions fast.
        self._shape_by_field = np.ascontiguousarray(self.shape.transpose(2, 0, 1, 3))
        # Which fields each time-derivative order needs (only those are interpolated).
        self._fields_of_order = {
            k: sorted({self._field_index[f] for f, order in gen.QUANTITIES.values() if order == k}) for k in range(3)
        }
        # Weighted N^T for the element integrals: f_e = sum_g w_g L/2 N^T density.
        weighted = self.weights[:, :, None, None] * self.shape
        self._weighted_shape_T = np.ascontiguousarray(
            weighted.reshape(self.n_elements, n_gauss * nf, 2 * DOF_PER_NODE).transpose(0, 2, 1)
        )

    # ------------------------------------------------------------------ helpers
    def _batch(self, a, name):
        a = np.asarray(a, dtype=float)
        single = a.ndim == 1
        if single:
            a = a[None, :]
        if a.ndim != 2 or a.shape[1] != self.n_all:
            raise ValueError(
                f"{name} has shape {np.shape(a)}: must be ({self.n_all},) or (B, {self.n_all}) "
                f"(5 DOF x {self.n_nodes} nodes, constrained DOF included)"
            )
        return a, single

    def _element_states(self, a):
        """Element DOF vectors (element, 10, batch): node e followed by node e + 1."""
        nodal = a.reshape(a.shape[0], self.n_nodes, DOF_PER_NODE)
        return np.concatenate([nodal[:, :-1], nodal[:, 1:]], axis=2).transpose(1, 2, 0)

    def _quantities(self, states):
        """Parameters and the quantities of gen.QUANTITIES at the Gauss points.

        ``states`` maps the time-derivative order (0, 1, 2) to a (batch, n_all) array;
        each quantity is an (element, gauss, batch) array.
        """
        out = dict(self.parameters)
        for order, a in states.items():
            idx = self._fields_of_order[order]
            values = np.matmul(self._shape_by_field[idx], self._element_states(a)[None])
            position = {k: j for j, k in enumerate(idx)}
            for name, (field, k) in gen.QUANTITIES.items():
                if k == order:
                    out[name] = values[position[self._field_index[field]]]
        return out

    def _call(self, function, values):
        return getattr(gen, function)(**{a: values[a] for a in gen.ARGUMENTS[function]})

    def _integrate(self, density):
        """sum over elements and Gauss points of w L/2 density -> (batch,)."""
        density = np.broadcast_to(density, (self.n_elements, self.n_gauss, density.shape[-1]))
        return np.einsum("eg,egb->b", self.weights, density)

    def _generalized_force(self, densities, batch):
        """-int sum_f N_f^T density_f dx, assembled into (batch, n_all)."""
        nf = len(gen.FIELDS)
        stacked = np.zeros((self.n_elements, self.n_gauss, nf, batch))
        for field, d in densities.items():
            stacked[:, :, self._field_index[field], :] = d
        fe = -np.matmul(self._weighted_shape_T, stacked.reshape(self.n_elements, self.n_gauss * nf, batch))
        # element e owns DOF 5e .. 5e + 9 (nodes e and e + 1): two shifted sums, no scatter
        out = np.zeros((self.n_nodes, DOF_PER_NODE, batch))
        out[:-1] += fe[:, :DOF_PER_NODE]
        out[1:] += fe[:, DOF_PER_NODE:]
        return out.reshape(self.n_all, batch).T

    # ------------------------------------------------------------------ public API
    def forces(self, q, qd, qdd):
        """Nonlinear generalized forces of the complete model (Eqs. 3.42-3.44, re-derived).

        Parameters
        ----------
        q, qd, qdd : array (B, n_all) or (n_all,)
            Displacements (m, rad), velocities (m/s, rad/s) and accelerations
            (m/s^2, rad/s^2) of all DOF, absolute torsion angles.

        Returns
        -------
        f_K, f_G, f_M : arrays like ``q``
            Right-hand-side generalized forces (N on v, w; N m on phi, theta) of
            ``M q'' + K q = f_K + f_G + f_M + ...``: minus the gradient of U_NL
            (Eqs. 3.14-3.16), and the velocity-product and acceleration parts of
            ``-(d/dt dT_NL/dq_dot - dT_NL/dq)`` (Eq. 3.24).
        """
        q, single = self._batch(q, "q")
        qd, _ = self._batch(qd, "qd")
        qdd, _ = self._batch(qdd, "qdd")
        if not q.shape == qd.shape == qdd.shape:
            raise ValueError(f"q, qd, qdd must have the same shape (got {q.shape}, {qd.shape}, {qdd.shape})")
        values = self._quantities({0: q, 1: qd, 2: qdd})
        b = q.shape[0]
        out = tuple(
            self._generalized_force(self._call(fn, values), b)
            for fn in ("stiffness_densities", "gyroscopic_densities", "mass_densities")
        )
        return tuple(f[0] for f in out) if single else out

    def _compiled_operands(self):
        """The shape rows by their non-zero local DOF (each field reads 2 or 4 of the element's 10),
        the weights and the section parameters, as :func:`drillstring._geometric_kernel.geometric_total` takes them."""
        nz = [np.flatnonzero(np.any(self.shape[:, :, f, :] != 0, axis=(0, 1))) for f in range(self.shape.shape[2])]
        width = max(len(c) for c in nz)
        local = np.zeros((len(nz), width), dtype=np.int64)
        compact = np.zeros(self.shape.shape[:3] + (width,))
        for f, cols in enumerate(nz):
            local[f, :cols.size] = cols
            compact[:, :, f, :cols.size] = self.shape[:, :, f, cols]  # padding: zero coefficients at DOF 0
        par = {k: np.ascontiguousarray(v.reshape(-1)) for k, v in self.parameters.items()}
        return compact, local, np.ascontiguousarray(self.weights), par["EI"], par["GI"], par["rhoJ"]

    def total(self, q, qd, qdd):
        """``f_K + f_G + f_M`` (N, N m), same shapes as :meth:`forces`, from the compiled element loop
        (:func:`drillstring._geometric_kernel.geometric_total`: the same quadrature of the same generated densities,
        summed per field before the product with ``N^T``; equal to the sum of :meth:`forces` to round-off)."""
        from ._geometric_kernel import geometric_total

        q, single = self._batch(q, "q")
        qd, _ = self._batch(qd, "qd")
        qdd, _ = self._batch(qdd, "qdd")
        if not q.shape == qd.shape == qdd.shape:
            raise ValueError(f"q, qd, qdd must have the same shape (got {q.shape}, {qd.shape}, {qdd.shape})")
        if not hasattr(self, "_compiled"):
            self._compiled = self._compiled_operands()
        out = np.empty_like(q)
        geometric_total(np.ascontiguousarray(q), np.ascontiguousarray(qd), np.ascontiguousarray(qdd),
                                 *self._compiled, out)
        return out[0] if single else out

    def strain_energy(self, q):
        """Nonlinear strain energy U_NL (J) of Eqs. 3.14-3.16 by Gauss quadrature.

        Parameters
        ----------
        q : array (B, n_all) or (n_all,)
            Displacements (m, rad), absolute torsion angles.

        Returns
        -------
        array (B,) or float
        """
        q, single = self._batch(q, "q")
        u = self._integrate(self._call("strain_energy_density", self._quantities({0: q})))
        return u[0] if single else u

    def kinetic_energy(self, q, qd):
        """Gyroscopic kinetic energy T_NL = int rho I_p phi_dot phi_z_dot phi_y dx (J), Eq. 3.24.

        Parameters
        ----------
        q, qd : array (B, n_all) or (n_all,)
            Displacements (m, rad) and velocities (m/s, rad/s).

        Returns
        -------
        array (B,) or float
        """
        q, single = self._batch(q, "q")
        qd, _ = self._batch(qd, "qd")
        if q.shape != qd.shape:
            raise ValueError(f"q and qd must have the same shape (got {q.shape}, {qd.shape})")
        t = self._integrate(self._call("kinetic_energy_density", self._quantities({0: q, 1: qd})))
        return t[0] if single else t


if __name__ == "__main__":  # pragma: no cover
    print(write_generated())
