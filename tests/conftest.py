"""Shared fixtures of the physics test suite.

Reference values are typed here from the dissertation (Table 5.1, Table 5.2,
Table 4.1 of the dissertation, CITATION.cff) and from ``docs/model_notes.md`` so that the tests
compare the library against an independent source, never against its own output.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from drillstring import DrillString, load_model
from drillstring.modal import modal_analysis

# ----------------------------------------------------------------- Table 5.1 (typed)
E_TABLE = 210.0e9  # Pa
NU_TABLE = 0.30  # docs/model_notes.md row 9
RHO_TABLE = 7800.0  # kg/m^3
G_ACC_TABLE = 9.81  # m/s^2
HOLE_TABLE = 0.416  # m (D_bit, hole diameter)
# (name, length m, outer diameter m, inner diameter m), top to bit
SECTIONS_TABLE = [
    ("drill_pipe", 2000.0, 0.1492, 0.1281),
    ("bha_1", 273.11, 0.1692, 0.1016),
    ("bha_2", 115.55, 0.2023, 0.0768),
    ("bha_3", 163.63, 0.2413, 0.0768),
    ("bha_4", 29.30, 0.2420, 0.0759),
]
# BHA eccentricity e = 0.05 D_o (Sec. 5, docs/model_notes.md §2); none in the drill pipe
ECC_RATIO_TABLE = [0.0, 0.05, 0.05, 0.05, 0.05]
# ----------------------------------------------------------------- Table 5.2 (typed)
ELEMENTS_MESH_N = [48, 24, 12, 12, 4]
TOTAL_DOF_TABLE = {"n": 500, "2n": 1000, "3n": 1500, "4n": 2000, "5n": 2500}
# ----------------------------------------------------------------- Table 4.1 (typed)
XI_PERCENT_TABLE = np.array([0.40, 0.20, 0.27, 0.38, 0.40, 0.44])
FREQ_HZ_TABLE = np.array([6.78, 26.93, 60.46, 106.59, 166.46, 242.49])
WSTAR_TABLE = np.array([1.00, 3.97, 8.92, 15.72, 24.55, 35.77])

WOB_REFERENCE = 220.0e3  # N, Sec. 5.1


def tube_area(do: float, di: float) -> float:
    return math.pi / 4.0 * (do**2 - di**2)


def tube_second_moment(do: float, di: float) -> float:
    return math.pi / 64.0 * (do**4 - di**4)


def tube_polar_moment(do: float, di: float) -> float:
    return math.pi / 32.0 * (do**4 - di**4)


def shear_modulus_table() -> float:
    return E_TABLE / (2.0 * (1.0 + NU_TABLE))


@pytest.fixture(scope="module")
def one_blas_thread():
    """One BLAS thread for a module: the dense eigensolver of the model set-up is many times slower
    with BLAS threads contending on busy cores.  Use with ``pytestmark = pytest.mark.usefixtures(...)``."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        yield


@pytest.fixture(scope="session")
def default_document():
    """A private deep copy of the parsed ``config/model.yaml`` document."""
    return copy.deepcopy(load_model().document)


@pytest.fixture
def document(default_document):
    """A fresh, mutable copy of the default document for one test."""
    return copy.deepcopy(default_document)


@pytest.fixture(scope="session")
def params():
    return load_model()


@pytest.fixture(scope="session")
def custom_params(default_document):
    """Factory: a parameter set with the given sections and no gravity/stabilizers.

    ``sections`` is a list of ``(name, length, outer, inner, elements)``.  Gravity
    is 0 (so f_a = -W_ob is constant), no stabilizers, no eccentricity.
    """

    def make(sections, gravity=0.0, positions=(), hole=None):
        doc = copy.deepcopy(default_document)
        template = doc["sections"][0]
        new = []
        for name, length, do, di, elements in sections:
            s = copy.deepcopy(template)
            s["name"] = name
            s["length"]["value"] = float(length)
            s["outer_diameter"]["value"] = float(do)
            s["inner_diameter"]["value"] = float(di)
            s["elements"]["value"] = int(elements)
            s["eccentricity_ratio"]["value"] = 0.0
            s["eccentricity_phase"]["value"] = 0.0
            new.append(s)
        doc["sections"] = new
        doc["gravity"]["value"] = float(gravity)
        doc["stabilizers"]["positions"]["value"] = [float(x) for x in positions]
        if hole is not None:
            doc["borehole"]["diameter"]["value"] = float(hole)
        return load_model(doc)

    return make


@pytest.fixture(scope="module")
def model_4n(params):
    """Default string, mesh 4n, W_ob = 220 kN, with stabilizers (Sec. 5.1)."""
    return DrillString(params, "4n", WOB_REFERENCE)


@pytest.fixture(scope="module")
def modes_4n(model_4n):
    return modal_analysis(model_4n)


@pytest.fixture(scope="module")
def model_n(params):
    return DrillString(params, "n", WOB_REFERENCE)


@pytest.fixture(scope="module")
def modes_n(model_n):
    return modal_analysis(model_n)
