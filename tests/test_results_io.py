"""Reading result files (drillstring.results): the stamp of every kind of result file, the one
parameter-hash check, the gathered maps' profile section; and the JSON form of the numbers (drillstring.results_io)."""

import json
import warnings
from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

from drillstring import results_io as rio
from drillstring.results import GridMap, check_parameter_hash, result_stamp
from drillstring.results.files import write_json, write_npz

STAMP = {"code_version": "abc1234", "created": "2026-01-01T00:00:00+00:00", "parameter_hash": "made",
         "profile_hash": "p1"}


def gathered_map(path, damping="rayleigh", profile_document=None, **attrs):
    """A gathered netCDF map of one law on a 1 x 2 grid, with the attributes of a stamp."""
    document = profile_document or {"maps": {"duration": 1}, "figures": {}}
    ds = xr.Dataset({"severe": (("damping", "wob", "rpm"), np.array([[[0, 1]]]))},
                    coords={"damping": [damping], "wob": [100.0], "rpm": [60.0, 120.0]},
                    attrs={**STAMP, **attrs, "profile_document": json.dumps(document, sort_keys=True)})
    ds.to_netcdf(path, engine="h5netcdf")
    return path


def test_the_stamp_of_each_kind_of_result_file(tmp_path):
    js = result_stamp(write_json(tmp_path / "r.json", {"x": 1}, STAMP))
    assert {k: js[k] for k in STAMP} == STAMP and set(js) - set(STAMP) == {"content_sha256"}  # its data's checksum
    assert result_stamp(write_npz(tmp_path / "r.npz", STAMP, x=np.zeros(2))) == STAMP
    nc = result_stamp(gathered_map(tmp_path / "map_rayleigh.nc"))
    assert {k: nc[k] for k in STAMP} == STAMP and "profile_document" in nc
    (tmp_path / "table.csv").write_text("a,b\n")
    assert result_stamp(tmp_path / "table.csv") == {}


def test_the_parameter_hash_check(tmp_path):
    path = gathered_map(tmp_path / "map_rayleigh.nc")
    with pytest.warns(UserWarning, match=r"parameter_hash made, the current one is now; rerun it"):
        stamp = check_parameter_hash(path, SimpleNamespace(hash="now"), advice="rerun it")
    assert stamp["parameter_hash"] == "made"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_parameter_hash(path, SimpleNamespace(hash="made"))  # the same parameters
        check_parameter_hash(path, SimpleNamespace(hash="now"), stamp={})  # no hash: nothing to check


def test_a_gathered_map_is_compared_on_the_section_that_made_it(tmp_path):
    path = gathered_map(tmp_path / "map_rayleigh.nc")
    profile = SimpleNamespace(name="quick", document={"maps": {"duration": 1}, "figures": {"dpi": 300}})

    class Map(GridMap):
        SECTION = "maps"

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # another figures section may change freely
        ds = Map.load(path, "rayleigh", profile)
    assert ds["severe"].values.tolist() == [[0, 1]]
    profile.document["maps"] = {"duration": 2}
    with pytest.warns(UserWarning, match="another maps section of profile quick; rerun"):
        Map.load(path, "rayleigh", profile, advice="; rerun")


def test_numbers_as_json_and_text():
    assert rio.listed(np.array([[1.0, np.nan]])) == [[1.0, None]]
    assert rio.no_nan({"a": float("nan"), "b": {"c": 2.0, "d": float("inf")}}) == {"a": None, "b": {"c": 2.0, "d": None}}
    assert rio.percent(0.1234) == "12.3 %" and rio.percent(float("nan")) == "n/a"
