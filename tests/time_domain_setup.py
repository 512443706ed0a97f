"""Set-up shared by the time-domain tests (test_timedomain, test_integrator, test_unbalance): parameter
variants and the modes of mesh n, with the former start (rigid rotation at Omega) for which their closed
forms are written.  Import the fixtures by name into a test module to use them."""

from __future__ import annotations

import pytest

from drillstring import load_model
from drillstring.timedomain import TimeDomainModel

WOB = 220.0e3  # N, Sec. 5.1


# ------------------------------------------------------------------ parameter helpers
def with_values(params, **changes):
    """Validated copy with several quantities changed (keys use '__' for '.')."""
    for key, value in changes.items():
        params = params.replace_value(key.replace("__", "."), value)
    return params


def no_eccentricity(params):
    for k in range(len(params.sections)):
        params = params.replace_value(f"sections.{k}.eccentricity_ratio", 0.0)
    return params


def no_contact(params, hole=100.0):
    """A borehole so wide that no node ever reaches the wall."""
    return params.replace_value("borehole.diameter", hole)


@pytest.fixture(scope="module")
def params():
    """The model with the former start (rigid rotation at Omega): the closed forms of these tests
    (step responses, static twist, start values) are written for it.  The default start from rest
    is verified in tests/test_lateral_response.py."""
    return load_model().replace_value("analysis.initial_state", "rigid_rotation")


@pytest.fixture(scope="module")
def quiet_params(params):
    """No eccentricity, no wall contact: torsion decouples from the lateral families."""
    return no_contact(no_eccentricity(params))


@pytest.fixture(scope="module")
def quiet_modal(quiet_params):
    """Modes of mesh n without eccentricity (damping, bit and hole do not change M or K)."""
    return TimeDomainModel(quiet_params, "n", WOB, kind="reduced", n_modes=10).modal


@pytest.fixture(scope="module")
def default_modal(params):
    return TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=10).modal
