"""What the Monte Carlo step's A^-1 products would cost if the speeds of a W_ob row shared their germs.

The Monte Carlo block's floor is one product per member and step with that member's dense
``A^-1 = (I + dt/2 C)^-1`` (the lateral modes of the reduced model, 243 at the paper's 500 modes).
Today every grid point draws its own random damping matrices, so every member has its own matrix.
It is read once a step for two right-hand sides (y and z), from its packed upper triangle
(``drillstring._kernels.sym_pair_product``).

If the samples of one W_ob row shared their germs across the row's top speeds (common random
numbers; C depends on W_ob through the modes, not on the speed), one matrix would serve 2 x n_rpm
right-hand sides. It could then be read once for all of them, as a GEMM. This benchmark times both
layouts on the same matrices in one run, interleaved, best of ``--repeats``:

    python benchmarks/bench_shared_germs.py                     # native
    OPENBLAS_CORETYPE=Haswell NUMBA_CPU_NAME=haswell python benchmarks/bench_shared_germs.py --out ..._avx2.json

It measures the products alone; the rest of the step (the restricted forces, the bit) is the same in
both layouts. The floor and the step loop beside it are in ``bench_kernel.py``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kernel import _blas_info  # noqa: E402

from drillstring import _kernels as K  # noqa: E402
from drillstring.config import load_model  # noqa: E402
from drillstring.provenance import stamp, write_json  # noqa: E402

OUT = Path(__file__).resolve().parent / "results" / "shared_germs.json"


def _matrices(n: int, count: int, seed: int) -> np.ndarray:
    """Symmetric positive definite matrices of the shape of ``A^-1`` (a random Gram matrix plus I)."""
    rng = np.random.default_rng(seed)
    G = rng.standard_normal((count, n, n)) / np.sqrt(n)
    return np.einsum("bij,bkj->bik", G, G) * 0.05 + np.eye(n)


def measure(n: int, samples: int, speeds: int, steps: int, repeats: int) -> dict:
    B = samples * speeds  # members of one block: every (sample, speed) of a W_ob row
    A = _matrices(n, samples, seed=1)
    iu = np.triu_indices(n)
    # today's layout: one matrix per member (here the sample's matrix repeated, as the memory traffic is
    # what is measured: each member's copy is read on its own)
    Ap = np.ascontiguousarray(np.repeat(A[:, iu[0], iu[1]], speeds, axis=0))
    R = np.random.default_rng(2).standard_normal((B, 2, n))
    D = np.empty_like(R)
    # shared germs: the sample's matrix applied to its speeds' y and z at once, (samples, 2 speeds, n) @ A
    Rs = np.ascontiguousarray(R.reshape(samples, speeds * 2, n))
    Ds = np.empty_like(Rs)
    K.sym_pair_product(Ap, R, D)  # compile, and check that both layouts compute the same products
    np.matmul(Rs, A, out=Ds)
    assert np.allclose(Ds.reshape(B, 2, n), D, rtol=1e-12, atol=1e-12)
    best = {"per_member_packed": np.inf, "shared_gemm": np.inf}
    with threadpool_limits(limits=1, user_api="blas"):
        for _ in range(repeats):
            t = time.perf_counter()
            for _ in range(steps):
                K.sym_pair_product(Ap, R, D)
            best["per_member_packed"] = min(best["per_member_packed"], time.perf_counter() - t)
            t = time.perf_counter()
            for _ in range(steps):
                np.matmul(Rs, A, out=Ds)
            best["shared_gemm"] = min(best["shared_gemm"], time.perf_counter() - t)
    fma = B * 2 * n * n * steps  # multiply-adds of the products (the full matrix: n^2 per right-hand side)
    return {"lateral_modes": n, "samples": samples, "speeds": speeds, "members": B, "steps": steps,
            "repeats": repeats, "wall_s": best,
            "gflop_per_s": {k: 2 * fma / v / 1e9 for k, v in best.items()},
            "per_member_over_shared": best["per_member_packed"] / best["shared_gemm"]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--modes", type=int, default=243, help="lateral modes of one family (paper: 243)")
    ap.add_argument("--samples", type=int, default=6, help="samples in one block")
    ap.add_argument("--speeds", type=int, default=11, help="top speeds of a W_ob row (11 x 11 grid: 11)")
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    for name in ("modes", "samples", "speeds", "steps", "repeats"):
        if getattr(args, name) < 1:
            ap.error(f"--{name} {getattr(args, name)!r}: must be >= 1")
    res = measure(args.modes, args.samples, args.speeds, args.steps, args.repeats)
    res["machine"] = _blas_info()
    meta = stamp(load_model(), None, cpus=os.cpu_count())
    meta["parameter_file"] = os.path.relpath(meta["parameter_file"])
    write_json(args.out, res, meta)
    print(f"{res['members']} members, {args.modes} modes, {args.steps} steps: per-member packed "
          f"{res['wall_s']['per_member_packed']:.3f} s, shared germs (GEMM) {res['wall_s']['shared_gemm']:.3f} s, "
          f"ratio {res['per_member_over_shared']:.2f}")


if __name__ == "__main__":
    main()
