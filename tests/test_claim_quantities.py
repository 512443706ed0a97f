"""The quantities that read the subspace MAC and the FRF bands at the resonances (drillstring.claim_quantities),
on results written by hand."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from drillstring.claim_quantities import QUANTITIES

# a claim's parts as the registry would declare them: the text's mode with its tolerance
MAC_CLAIM = {"mesh": "4n", "value": {"text": 200, "rel": 0.15}, "drop_count": 3, "drop_window": 5}


def _mac_source(params, mac_subspace):
    mc = {"meshes": ["4n"], "mac": {"4n": np.ones(200)}, "mac_subspace": {"4n": np.asarray(mac_subspace, float)}}
    return SimpleNamespace(params=params, modal_convergence=lambda: mc)


def test_the_subspace_mac_quantities_find_the_first_and_the_sustained_divergence(params):
    """MAC 0.98 at mode 142 alone and 0.97 from mode 192 on at three of every five: the first divergent mode is 142,
    the sustained drop 192.  All above 0.99: one past the 200 compared modes where that lies beyond the accepted
    interval (140 +- 15 %), none where it lies inside (200 +- 15 %: more modes would be needed)."""
    first, sustained = QUANTITIES["mac_subspace_first_divergent_mode"], QUANTITIES["mac_subspace_sustained_drop_mode"]
    mac = np.ones(200)
    mac[141] = 0.98
    mac[[191, 193, 194, 197, 199]] = 0.97
    src = _mac_source(params, mac)
    assert first(src, MAC_CLAIM) == 142 and sustained(src, MAC_CLAIM) == 192
    src = _mac_source(params, np.ones(200))
    assert first(src, MAC_CLAIM) is None and sustained(src, MAC_CLAIM) is None  # 201 inside [170, 230]: no verdict
    narrow = {**MAC_CLAIM, "value": {"text": 140, "rel": 0.15}}
    assert first(src, narrow) == 201 and sustained(src, narrow) == 201  # past 161: diverges later than the text
    kind_only = {k: v for k, v in MAC_CLAIM.items() if k != "value"}  # a kind part ("diverges": exists)
    assert first(src, kind_only) is None and first(_mac_source(params, mac), kind_only) == 142
    # a file without the subspace MAC: not computed
    old = SimpleNamespace(params=params, modal_convergence=lambda: {"meshes": ["4n"], "mac": {"4n": np.ones(200)}})
    assert first(old, MAC_CLAIM) is None


def _frf_source(widths_at_modes, f_n=(0.4, 1.2, 2.7)):
    """Bands on a grid holding the natural frequencies: width w_i = max / min - 1 at mode i, 0.01 elsewhere."""
    f = np.union1d(np.linspace(0.05, 3.0, 60), f_n)
    lo = np.ones(f.size)
    hi = np.full(f.size, 1.01)
    hi[np.isin(f, f_n)] = 1.0 + np.asarray(widths_at_modes)
    frf = {"frequency_hz": f, "models": ["rayleigh"], "meta": {"natural_frequencies_hz": list(f_n)},
           "bands": {"rayleigh/0.5/nonprop": (lo, hi), "rayleigh/0.5/prop": (lo, lo * 1.02)}}
    return SimpleNamespace(frf=lambda: frf)


def test_the_band_width_at_the_resonances_reads_the_peaks_only():
    """Widths 0.3, 0.5 and 0.1 at the three modes and 0.01 between them: the mean at the modes is 0.3, the max 0.5,
    below 1.8 Hz 0.4; the mean over the whole grid (frf_band_measure) would be near 0.02."""
    q = QUANTITIES["frf_band_width_at_resonances"]
    src = _frf_source([0.3, 0.5, 0.1])
    claim = {"model": "rayleigh", "delta": 0.5}
    assert q(src, claim) == pytest.approx(0.3)
    assert q(src, {**claim, "reduce": "max"}) == pytest.approx(0.5)
    assert q(src, {**claim, "window": [0.0, 1.8]}) == pytest.approx(0.4)
    assert q(src, {**claim, "response": "prop"}) == pytest.approx(0.02)
    assert q(src, {**claim, "window": [2.8, 3.0]}) is None  # no mode there
    assert q(src, {"models": ["rayleigh"], "delta": 0.5}) == {"rayleigh": pytest.approx(0.3)}
    frf = src.frf()
    no_modes = SimpleNamespace(frf=lambda: {**frf, "meta": {}})
    assert q(no_modes, claim) is None  # a file written before the bands stored their modes
