#!/usr/bin/env python3
"""Compare two dynamic-map netCDF files variable by variable (exact, NaN-aware).

    python tests/cluster/compare_maps.py LOCAL.nc CLUSTER.nc

Exit status 0 when every data variable and coordinate is bit-for-bit equal
(``numpy.array_equal``, NaN == NaN for floating-point arrays) and the identity
attributes (parameter and profile hashes, damping model, shard count) agree;
1 when something differs (each difference is printed, naming the variable);
2 when a file cannot be read.

The stored values are compared, not decoded ones (no CF masking or scaling), so
the int8 flags' ``-1`` "unknown" values count like any other value.  Attributes
that legitimately differ between runs (creation date, wall times, code version)
are not compared.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

# attributes that say "made from the same inputs" (drillstring.maps.IDENTITY_KEYS less the shard count of a shard)
IDENTITY_ATTRS = ("parameter_hash", "profile", "profile_hash", "damping", "n_shards", "duration_s", "dt_s", "n_modes")


def _open(path: Path):
    import xarray as xr

    with xr.open_dataset(path, engine="h5netcdf", mask_and_scale=False, decode_times=False) as ds:
        return ds.load()


def _equal(a: np.ndarray, b: np.ndarray) -> bool:
    if a.shape != b.shape:
        return False
    nan_aware = a.dtype.kind in "fc" and b.dtype.kind in "fc"
    return bool(np.array_equal(a, b, equal_nan=nan_aware))


def _describe(a: np.ndarray, b: np.ndarray) -> str:
    if a.shape != b.shape:
        return f"shape {a.shape} vs {b.shape}"
    if a.dtype.kind in "fciub" and b.dtype.kind in "fciub":
        fa, fb = a.astype(float), b.astype(float)
        same = (fa == fb) | (np.isnan(fa) & np.isnan(fb))
        bad = np.argwhere(~same)
        first = tuple(int(i) for i in bad[0]) if bad.size else ()
        with np.errstate(invalid="ignore"):
            diff = np.nanmax(np.abs(fa - fb)) if np.any(~np.isnan(fa - fb) & ~same) else float("nan")
        return (f"{len(bad)} of {a.size} elements differ; first at index {first}: "
                f"{a[first].item()!r} vs {b[first].item()!r}; max |difference| {diff:.6g}")
    return "values differ"


def compare(path_a: Path, path_b: Path) -> list[str]:
    a, b = _open(path_a), _open(path_b)
    problems: list[str] = []
    va, vb = set(a.data_vars), set(b.data_vars)
    for name in sorted(va - vb):
        problems.append(f"variable {name!r}: only in {path_a}")
    for name in sorted(vb - va):
        problems.append(f"variable {name!r}: only in {path_b}")
    ca, cb = set(a.coords), set(b.coords)
    for name in sorted(ca ^ cb):
        problems.append(f"coordinate {name!r}: only in {path_a if name in ca else path_b}")
    for kind, names in (("coordinate", sorted(ca & cb)), ("variable", sorted(va & vb))):
        for name in names:
            x, y = a[name], b[name]
            if x.dims != y.dims:
                problems.append(f"{kind} {name!r}: dims {x.dims} vs {y.dims}")
                continue
            if x.dtype != y.dtype:
                problems.append(f"{kind} {name!r}: dtype {x.dtype} vs {y.dtype}")
            if _equal(x.values, y.values):
                print(f"  equal  {kind:10s} {name:28s} {str(x.dtype):8s} {x.shape}")
            else:
                problems.append(f"{kind} {name!r}: {_describe(x.values, y.values)}")
    for key in IDENTITY_ATTRS:
        if str(a.attrs.get(key)) != str(b.attrs.get(key)):
            problems.append(f"attribute {key!r}: {a.attrs.get(key)!r} vs {b.attrs.get(key)!r}")
    return problems


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        print("usage: compare_maps.py A.nc B.nc", file=sys.stderr)
        return 2
    path_a, path_b = (Path(p) for p in argv)
    print(f"comparing {path_a}\n     with {path_b}")
    try:
        problems = compare(path_a, path_b)
    except (OSError, ValueError) as exc:
        print(f"compare_maps: cannot read the maps: {exc}", file=sys.stderr)
        return 2
    if problems:
        for p in problems:
            print(f"  DIFFERS {p}")
        print(f"compare_maps: FAIL: {len(problems)} difference(s), first: {problems[0]}")
        return 1
    print("compare_maps: maps are identical (every variable and coordinate, NaN-aware)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
