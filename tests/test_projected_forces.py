"""The nonlinear forces of a step on the generalised coordinates (drillstring.projected_forces): the restricted
evaluation (rows of the mode matrices, compiled passes) against the full-vector one (every DOF and
:meth:`TimeDomainModel.nonlinear_forces`, whose forces tests/test_timedomain.py and tests/test_unbalance.py
check by hand), step by step on states that touch the wall, with unbalance, in a batch."""

from __future__ import annotations

import numpy as np
import pytest

from drillstring import load_model
from drillstring.fem import DOF_PER_NODE, V, W
from drillstring.projected_forces import FullVectorForces, RestrictedForces
from drillstring.timedomain import TimeDomainModel

WOB = 160.0e3


def _states(model, steps: int, B: int, seed: int = 3):
    """``steps`` generalised states of a batch: lateral displacements reaching 1.3 r_c somewhere (every member
    touches at some nodes, not at others), twists of a few degrees, all changing from step to step."""
    rng = np.random.default_rng(seed)
    states = []
    for _ in range(steps):
        x = {f: rng.standard_normal((B, fam.n)) / (1.0 + np.arange(fam.n)) for f, fam in model.families.items()}
        u = {f: model.families[f].to_physical(x[f])[:, model.family_all[f] % DOF_PER_NODE == c] for f, c in (("y", V), ("z", W))}
        nodes = model.family_all["y"][model.family_all["y"] % DOF_PER_NODE == V] // DOF_PER_NODE
        scale = 1.3 / np.max(np.hypot(u["y"], u["z"]) / model.r_c[nodes], axis=1)
        x["y"], x["z"] = x["y"] * scale[:, None], x["z"] * scale[:, None]
        x["torsion"] *= 0.05
        states.append(x)
    return states


@pytest.mark.parametrize("kind", ["reduced", "full"])
def test_restricted_forces_equal_the_full_vector_forces_step_by_step(kind):
    p = load_model().replace_value("borehole.diameter", 0.30)
    model = TimeDomainModel(p, "n", WOB, kind=kind, n_modes=40)
    Omega, dt = np.array([4.0, 8.0, 12.0]), 1e-3
    xs = _states(model, 5, Omega.size)
    full, restricted = FullVectorForces(model, Omega, dt), RestrictedForces(model, Omega, dt)
    assert restricted.ecc and restricted.gather == (kind == "full")
    for ev in (full, restricted):
        ev.start(xs[1], xs[0])
    touched = 0
    for n in range(1, len(xs) - 1):
        theta = Omega * n * dt
        a = {f: g.copy() for f, g in full.evaluate(n, xs[n], xs[n - 1], theta).items()}
        b = restricted.evaluate(n, xs[n], xs[n - 1], theta)
        for f in a:
            np.testing.assert_allclose(b[f], a[f], rtol=0, atol=1e-11 * np.abs(a[f]).max(), err_msg=f"{f}, step {n}")
        for name in ("ratio", "r_obs", "v_obs", "w_obs"):
            np.testing.assert_allclose(getattr(restricted, name), getattr(full, name), rtol=1e-13, atol=0, err_msg=name)
        touching = np.zeros_like(full.touch)
        touching[:, np.searchsorted(full.touch_nodes, restricted.touch_nodes)] = restricted.touch
        np.testing.assert_array_equal(touching, full.touch)
        touched += int(full.touch.sum())
        for ev in (full, restricted):
            ev.advance(xs[n + 1])
    assert touched > 0 and not full.touch.all()  # some nodes in contact, others free
