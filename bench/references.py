"""Reference timings for one implicit MCF step, (M + tL) x = M x0 with 3 right-hand sides, on the
same generated meshes as decflow's benchmark (read from OBJ files that bench/export-meshes.mjs writes):
(a) libigl's Python bindings for assembly (cotmatrix, barycentric massmatrix) with scipy's sparse
solver (SuperLU via `factorized`), and (b) the same assembly with CHOLMOD through scikit-sparse when
it is installed. Prints one JSON line per case, like the native and WASM runners.

usage: python bench/references.py DIR [--reps N]
       python bench/references.py --obj-read FILE [--reps N]   (libigl's read_triangle_mesh on FILE)
       python bench/references.py --torus NU NV [--ratio R]    (one CHOLMOD step on decflow's torus)
"""
import json
import sys
import time

import igl
import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import factorized

try:
    from sksparse.cholmod import analyze  # type: ignore
except Exception:  # scikit-sparse is optional
    analyze = None


def median(xs):
    xs = sorted(xs)
    return xs[len(xs) // 2]


def step_scipy(v, f, t):
    L = -igl.cotmatrix(v, f)  # PSD cotan Laplacian (igl's is negative semidefinite)
    M = igl.massmatrix(v, f, igl.MASSMATRIX_TYPE_BARYCENTRIC)
    A = (M + t * L).tocsc()
    solve = factorized(A)
    b = M @ v
    return np.column_stack([solve(b[:, k]) for k in range(3)])


def make_cholmod_step():
    state = {}

    def step(v, f, t):
        L = -igl.cotmatrix(v, f)
        M = igl.massmatrix(v, f, igl.MASSMATRIX_TYPE_BARYCENTRIC)
        A = (M + t * L).tocsc()
        if "sym" not in state:  # symbolic analysis once per connectivity, as decflow does
            state["sym"] = analyze(A)
        factor = state["sym"].cholesky(A)
        return factor(M @ v)

    return step


def obj_read(path, reps):
    """libigl's OBJ reader on one file (bench/obj-io.mjs compares decflow's reader with it)."""
    times, cpu = [], []
    for _ in range(reps):
        t0, c0 = time.perf_counter(), time.process_time()
        v, f = igl.read_triangle_mesh(path)
        times.append((time.perf_counter() - t0) * 1e3)
        cpu.append((time.process_time() - c0) * 1e3)
    print(json.dumps({"case": "igl.read_triangle_mesh", "file": path, "vertices": int(v.shape[0]),
                      "faces": int(f.shape[0]), "median_ms": median(times), "cpu_ms": median(cpu), "reps": reps}),
          flush=True)


def torus(nu, nv, big_r=1.0, r=0.4):
    """decflow's `surfaces::torus`: vertex (i, j) = i·nv + j at θ = 2πi/nu, φ = 2πj/nv; each quad
    (i, j), (i+1, j), (i+1, j+1), (i, j+1) = a, b, c, d split into a b c and a c d."""
    th = 2 * np.pi * np.arange(nu) / nu
    ph = 2 * np.pi * np.arange(nv) / nv
    rho = big_r + r * np.cos(ph)[None, :]
    v = np.stack([rho * np.cos(th)[:, None], rho * np.sin(th)[:, None], np.broadcast_to(r * np.sin(ph)[None, :], (nu, nv))], axis=-1)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    vid = lambda a, b: (a % nu) * nv + (b % nv)
    a, b, c, d = vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)
    f = np.stack([np.stack([a, b, c], -1), np.stack([a, c, d], -1)], axis=2).reshape(-1, 3)
    return v.reshape(-1, 3).copy(), f.astype(np.int64)


def torus_step(nu, nv, ratio):
    """One first implicit MCF step (M + tL) x = M x0, t = ratio·h² (h² the mean squared edge length),
    with CHOLMOD: igl assembly, analysis, factorisation, solve, each timed, and the peak memory."""
    import resource
    v, f = torus(nu, nv)
    out = {"case": "CHOLMOD + igl first step torus", "vertices": int(v.shape[0]), "t_over_h2": ratio}
    t0 = time.perf_counter()
    L = -igl.cotmatrix(v, f)
    M = igl.massmatrix(v, f, igl.MASSMATRIX_TYPE_BARYCENTRIC)
    h2 = float(np.mean(igl.edge_lengths(v, f) ** 2))
    A = (M + ratio * h2 * L).tocsc()
    b = M @ v
    t1 = time.perf_counter()
    sym = analyze(A)
    t2 = time.perf_counter()
    factor = sym.cholesky(A)
    t3 = time.perf_counter()
    x = factor(b)
    t4 = time.perf_counter()
    out.update({"assemble_s": t1 - t0, "analyse_s": t2 - t1, "factor_s": t3 - t2, "solve_s": t4 - t3,
                "step_s": t4 - t0, "factor_nnz": int(factor.L().nnz),
                "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                "checksum": float(np.sum(x[:16, 0]))})
    print(json.dumps(out), flush=True)


def main():
    reps = int(sys.argv[sys.argv.index("--reps") + 1]) if "--reps" in sys.argv else 5
    if "--torus" in sys.argv:
        k = sys.argv.index("--torus")
        ratio = float(sys.argv[sys.argv.index("--ratio") + 1]) if "--ratio" in sys.argv else 100.0
        torus_step(int(sys.argv[k + 1]), int(sys.argv[k + 2]), ratio)
        return
    if "--obj-read" in sys.argv:
        obj_read(sys.argv[sys.argv.index("--obj-read") + 1], reps)
        return
    folder = sys.argv[1]
    for level, label in [(5, "10k"), (6, "41k"), (7, "164k")]:
        v, f = igl.read_triangle_mesh(f"{folder}/bench-sphere-{level}.obj")
        h2 = float(np.mean(igl.edge_lengths(v, f) ** 2))
        for ratio in (1.0, 100.0):
            t = ratio * h2
            solvers = [("scipy SuperLU + igl", step_scipy)]
            if analyze is not None:
                solvers.append(("CHOLMOD + igl", make_cholmod_step()))
            for name, step in solvers:
                step(v, f, t)  # warm-up (and the symbolic analysis for CHOLMOD)
                times = []
                for _ in range(reps):
                    t0 = time.perf_counter()
                    x = step(v, f, t)
                    times.append((time.perf_counter() - t0) * 1e3)
                print(json.dumps({"mesh": label, "t_over_h2": ratio, "solver": name, "median_ms": median(times),
                                  "reps": reps, "checksum": float(np.sum(x[:16]))}), flush=True)


if __name__ == "__main__":
    main()
