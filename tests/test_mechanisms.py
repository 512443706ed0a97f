"""The locked-torsion classification of a map's contact and backward whirl (issue 38).

* the rule: a flag that the lock removes is stick-slip-driven; one that survives is resonance-driven where
  the linear steady orbit reaches the clearance, other where it does not;
* physics: started on the linear steady orbit with the torsion locked, the lateral response stays on it
  until it touches (tests/test_lateral_response.py), so that run touches the wall exactly where the linear
  orbit reaches the clearance; the locked runs have S = 0.
"""

from __future__ import annotations

import numpy as np
import pytest

from drillstring import load_model
from drillstring.config import ConfigError
from drillstring.mechanisms import (CLASSES, POINT_FIELDS, band_shares, classify, classify_point, free_runs_from_map,
                                    severe_zone_without_wall)

pytestmark = pytest.mark.usefixtures("one_blas_thread")


@pytest.mark.parametrize("flags, linear, expected", [
    ((True, True, False, False), 2.0, "stick_slip_driven"),  # both flags removed by the lock
    ((True, False, False, True), 2.0, "stick_slip_driven"),  # a new flag of the locked run does not count
    ((True, True, True, False), 1.0, "resonance_driven"),
    ((False, True, False, True), 0.99, "other"),
])
def test_the_rule(flags, linear, expected):
    assert classify_point(*flags, linear) == expected


@pytest.fixture(scope="module")
def narrow():
    """Narrow hole (0.30 m), 160 kN: every speed touches; the linear orbit reaches the wall at 50 rpm only."""
    p = load_model().replace_value("borehole.diameter", 0.30)
    return classify(p, [160], [50, 80, 105, 130], 20.0, mesh="n", n_modes=60)


def test_locked_runs_and_the_linear_orbit(narrow):
    pts = narrow["points"]
    assert narrow["counts"] == {"points": 4, "flagged": 4, "diverged": 0}
    assert all(set(p) == set(POINT_FIELDS) for p in pts)
    linear = np.array([p["linear_radial_over_clearance"] for p in pts])
    assert np.all(np.abs(linear - 1.0) > 0.2), linear  # clear of the border: the test can decide
    assert [p["orbit_contact"] for p in pts] == list(linear >= 1.0)
    assert all(p["locked_severity_index"] == 0.0 for p in pts)
    assert all(p["severity_index"] > 0.0 and np.isfinite(p["no_wall_severity_index"]) for p in pts)
    for p in pts:
        assert p["impact_severity"] == pytest.approx(p["severity_index"] - p["no_wall_severity_index"])
        assert p["mechanism"] == classify_point(p["contact"], p["backward_whirl"], p["locked_contact"],
                                                p["locked_backward_whirl"], p["linear_radial_over_clearance"])
    assert pts[0]["mechanism"] == "resonance_driven"


def test_band_shares_count_every_flagged_point(narrow):
    shares = narrow["bands"]
    assert [shares[b]["flagged"] for b in ("40-70", "75-105", "110-140")] == [1, 2, 1]
    for b in shares.values():
        if b["flagged"]:
            assert sum(b[c]["count"] for c in CLASSES) == b["flagged"]
            assert sum(b[c]["share"] for c in CLASSES) == pytest.approx(1.0)
    assert band_shares([])["40-70"]["flagged"] == 0


def test_a_missing_map_is_one_line(tmp_path):
    with pytest.raises(ConfigError, match="no such file"):
        free_runs_from_map(tmp_path / "none.nc", load_model())


def test_a_map_changed_after_writing_is_refused_by_its_checksum(tmp_path):
    import xarray as xr

    from drillstring.results import ResultFileError
    from drillstring.results.files import write_dataset

    path = tmp_path / "results" / "quick" / "maps" / "map_rayleigh.nc"
    write_dataset(xr.Dataset({"severity_index": (("damping", "wob", "rpm"), [[[0.1, 0.2]]])},
                             coords={"damping": ["rayleigh"], "wob": [100.0], "rpm": [40.0, 80.0]}), path)
    ds = xr.open_dataset(path, engine="h5netcdf").load()
    ds["severity_index"][0, 0, 1] = 0.9  # the stored checksum is kept: the content no longer matches it
    path.write_bytes(bytes(ds.to_netcdf(engine="h5netcdf")))
    with pytest.raises(ResultFileError, match="differs from its checksum.*rule map_gather rebuilds it"):
        free_runs_from_map(path, load_model())


def test_severe_zone_without_wall_fills_the_holes_the_contact_makes():
    # a wedge: severe where W_ob >= 100 + 2 * (rpm - 40) kN; the wall drains some of its points (contact, S 0.1)
    wob = np.arange(20.0, 230.0, 10.0)
    rpm = np.arange(40.0, 145.0, 5.0)
    wedge = np.where(wob[:, None] >= 100 + 2 * (rpm[None, :] - 40), 1.2, 0.05)
    with_wall = wedge.copy()
    column_50 = [(w, 50.0) for w in wob if w >= 120.0]  # every severe point of 50 rpm touches: the column empties
    flagged = column_50 + [(220.0, 70.0)]  # a hole inside the 70 rpm column (its onset, 160 kN, stays)
    for w, r in flagged:
        with_wall[np.isclose(wob, w), np.isclose(rpm, r)] = 0.1
    points = [{"wob_kN": w, "rpm": r, "no_wall_severity_index": 1.2} for w, r in flagged]
    out = severe_zone_without_wall(wob, rpm, with_wall, points, threshold=0.8)
    # with the wall the 50 rpm column has no onset (above the grid) while 55 rpm has one: the onset falls
    assert out["with_wall"]["recedes"] is False
    assert out["with_wall"]["onset_kN"]["50"] is None
    # without it the wedge is back: its onset 100, 110, 120 ... kN rises with the speed
    assert out["without_wall"]["recedes"] is True
    assert out["without_wall"]["onset_kN"]["50"] == 120.0
    assert out["without_wall"]["severe_points"] == int((wedge > 0.8).sum())
    assert sorted(map(tuple, out["taken_by_wall"])) == sorted(flagged)
    assert out["added_by_wall"] == []


def test_severe_zone_without_wall_refuses_a_point_off_the_grid():
    with pytest.raises(ConfigError, match="not on the map's grid"):
        severe_zone_without_wall([20.0, 30.0], [40.0, 45.0], np.zeros((2, 2)),
                                 [{"wob_kN": 25.0, "rpm": 40.0, "no_wall_severity_index": 1.0}], threshold=0.8)
