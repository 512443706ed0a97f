"""Seeded ensembles (Sec. 5.3): each run repeated from perturbed lateral starts, to give the chaotic
indicators a spread.

In stick-slip with impact the indicators move by about 10 % with round-off, so a single-point claim is
judged on a seeded ensemble of its case.  The ensemble runs through
:func:`drillstring.integrator.simulate` and is read with :func:`drillstring.regimes.identify`; it lives
here, above both, so that the regimes import nothing of the integrator.
"""

from __future__ import annotations

import numpy as np

from .integrator import simulate

__all__ = ["ensemble_directions", "ensemble_key", "run_ensemble", "ensemble_settings"]


def ensemble_directions(size: int, seed: int) -> np.ndarray:
    """Directions (rad) of the ensemble's initial lateral displacements: member ``k`` gets the ``k``-th
    draw of one seeded stream, so a member's start depends on neither the case nor the batch."""
    return np.random.default_rng(int(seed)).uniform(0.0, 2.0 * np.pi, int(size))


def ensemble_key(case: str, damping: str = "rayleigh") -> str:
    """Key of a case's ensemble in a result file: the case for Rayleigh damping, else ``<case>/<damping>``."""
    return case if damping == "rayleigh" else f"{case}/{damping}"


def run_ensemble(model, rpm, damping, *, size: int, amplitude: float, seed: int,
                 **simulate_kwargs) -> list[list[dict]]:
    """The regimes of ``size`` runs per top speed, each started from a perturbed lateral state.

    ``damping`` is one law for every speed or one per speed.

    Every speed of ``rpm`` runs ``size`` times, member ``k`` displaced by ``amplitude`` (m) along
    the first lateral mode in the direction ``ensemble_directions(size, seed)[k]``
    (:meth:`TimeDomainModel.lateral_perturbation`), all in one batched call kept apart from the
    unperturbed runs (so those keep their round-off).  Returns ``[speed][member]`` regime dicts
    (:meth:`Regime.member`, without the contact positions).
    """
    rpm = [float(r) for r in np.atleast_1d(rpm)]
    directions = np.tile(ensemble_directions(size, seed), len(rpm))
    speeds = np.repeat(rpm, int(size))
    if not isinstance(damping, str):  # one law per speed
        damping = [str(d) for d in np.repeat(np.asarray(damping, object), int(size))]
    res = simulate(model, speeds, damping, initial_displacement=model.lateral_perturbation(directions, amplitude),
                   **simulate_kwargs)
    reg = model.regime(res)
    members = []
    for i in range(speeds.size):
        m = reg.member(i)
        m.pop("contact_positions_m")
        members.append(m)
    return [members[j * int(size):(j + 1) * int(size)] for j in range(len(rpm))]


def ensemble_settings(profile) -> dict:
    """The ensemble of every single-point claim (the profile's size, amplitude and seed): the keywords of
    :func:`run_ensemble`."""
    return {"size": int(profile["time_histories.ensemble_size"]),
            "amplitude": float(profile["time_histories.ensemble_amplitude"]),
            "seed": int(profile["time_histories.ensemble_seed"])}
