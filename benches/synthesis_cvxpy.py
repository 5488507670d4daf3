"""Theorem 4.1 written whole (the 21-state translational problem) in CVXPY,
solved by its Clarabel and SCS back ends, on the matrices the Rust bench
writes (same model, scaling, region and margin). Prints JSON: median solve
times (model building included) and optima."""

import json
import statistics
import sys
import time

import cvxpy as cp
import numpy as np


def build(d):
    a, b, t = (np.array(d[k]) for k in ("a", "b", "t"))
    n, m = b.shape
    tinv = np.diag(1.0 / np.diag(t))
    a, bu = tinv @ a @ t, tinv @ b
    r, c, xi, eps = d["radius"], d["centre"], d["xi"], d["margin"]
    q = cp.Variable((n, n), symmetric=True)
    y = cp.Variable((m, n))
    g = cp.Variable()
    gam = a @ q + bu @ y
    i = np.eye(n)
    disk = cp.bmat([[-r * q, c * q + gam], [c * q + gam.T, -r * q]])
    plane = 2 * xi * q + gam + gam.T
    hinf = cp.bmat([[gam + gam.T, bu, q @ t.T], [bu.T, -g * np.eye(m), np.zeros((m, n))], [t @ q, np.zeros((n, m)), -i]])
    cons = [q >> eps * i, disk << -eps * np.eye(2 * n), plane << -eps * i, hinf << -eps * np.eye(2 * n + m)]
    return cp.Problem(cp.Minimize(g), cons), g


def run(d, solver, reps):
    times, value = [], None
    for _ in range(reps):
        t0 = time.perf_counter()
        prob, g = build(d)
        prob.solve(solver=solver)
        times.append(time.perf_counter() - t0)
        value = float(g.value)
    return {"median_s": statistics.median(times), "gamma": value, "status": prob.status}


if __name__ == "__main__":
    d = json.load(open(sys.argv[1]))
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    out = {"clarabel": run(d, cp.CLARABEL, reps), "scs": run(d, cp.SCS, reps)}
    print(json.dumps(out))
