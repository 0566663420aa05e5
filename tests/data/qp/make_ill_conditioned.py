#!/usr/bin/env python3
"""Writes the ill-conditioned and badly scaled QPs of tests/data/qp (no numpy; deterministic).

H = Q diag(d) Q' with Q a product of three random Householder reflections (dense, orthogonal)
and d geometric from 1 to the stated condition number, so cond(H) is exactly that number.
Every problem is feasible by construction: the bounds are set around C U_f for a random U_f,
and g = -H U_far pulls the unconstrained minimiser far outside, so many rows are active.
Usage: python3 make_ill_conditioned.py OUT_DIR  (writes the files without their U block;
the committed files carry U from `cmpc qp solve --solver active_set`, checked against ipm).
"""
import math
import random
import sys


def householder_q(n, rng, reflections=3):
    q = [[1.0 if i == j else 0.0 for j in range(n)] for i in range(n)]
    for _ in range(reflections):
        v = [rng.gauss(0.0, 1.0) for _ in range(n)]
        vv = sum(x * x for x in v)
        # Q <- Q (I - 2 v v' / v'v)
        for i in range(n):
            s = sum(q[i][k] * v[k] for k in range(n)) * 2.0 / vv
            for j in range(n):
                q[i][j] -= s * v[j]
    return q


def hessian(n, condition, rng):
    q = householder_q(n, rng)
    d = [condition ** (k / (n - 1)) for k in range(n)]
    h = [[sum(q[i][k] * d[k] * q[j][k] for k in range(n)) for j in range(n)] for i in range(n)]
    for i in range(n):  # exact symmetry (the reader checks it)
        for j in range(i):
            h[i][j] = h[j][i]
    return h


def matvec(a, x):
    return [sum(r[k] * x[k] for k in range(len(x))) for r in a]


def bounds_around(cu, rng):
    lb, ub = [], []
    for c in cu:
        kind = rng.random()
        s1 = 0.0 if rng.random() < 0.2 else rng.random() * abs(c) * 0.1 + 1e-3 * abs(c)
        s2 = rng.random() * abs(c) * 0.1 + 1e-3 * abs(c)
        if kind < 0.1:
            lb.append(c); ub.append(c)
        elif kind < 0.5:
            lb.append(c - s1); ub.append(c + s2)
        elif kind < 0.75:
            lb.append(c - s1); ub.append(math.inf)
        else:
            lb.append(-math.inf); ub.append(c + s1)
    return lb, ub


def fmt(x):
    if x == math.inf:
        return "inf"
    if x == -math.inf:
        return "-inf"
    return repr(float(x))


def write(path, comment, h, g, c, lb, ub):
    with open(path, "w") as f:
        f.write("# cmpc condensed QP: minimize 0.5 U'HU + g'U subject to lb <= C U <= ub\n")
        for line in comment.strip().splitlines():
            f.write("# " + line + "\n")
        f.write(f"n {len(h)}\nm {len(c)}\nH\n")
        for r in h:
            f.write(" ".join(fmt(x) for x in r) + "\n")
        f.write("g\n" + " ".join(fmt(x) for x in g) + "\nC\n")
        for r in c:
            f.write(" ".join(fmt(x) for x in r) + "\n")
        f.write("lb\n" + " ".join(fmt(x) for x in lb) + "\n")
        f.write("ub\n" + " ".join(fmt(x) for x in ub) + "\n")


def problem(n, m, condition, rng, row_scale_decades=0.0, near_dependent_pairs=0, far=5.0):
    h = hessian(n, condition, rng)
    c = [[rng.gauss(0.0, 1.0) for _ in range(n)] for _ in range(m)]
    for p in range(near_dependent_pairs):  # row 2p+1 = row 2p turned by ~1e-9 rad
        c[2 * p + 1] = [x + 1e-9 * rng.gauss(0.0, 1.0) for x in c[2 * p]]
    if row_scale_decades > 0.0:
        for r in c:
            s = 10.0 ** rng.uniform(-row_scale_decades, row_scale_decades)
            r[:] = [s * x for x in r]
    u_f = [rng.gauss(0.0, 1.0) for _ in range(n)]
    u_far = [far * rng.gauss(0.0, 1.0) for _ in range(n)]
    g = [-x for x in matvec(h, u_far)]
    lb, ub = bounds_around(matvec(c, u_f), rng)
    return h, g, c, lb, ub


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    rng = random.Random(20261213)
    write(f"{out}/ill_conditioned_hessian.txt",
          "Ill-conditioned: dense H with condition number 1e9 (eigenvalues 1..1e9), 60 well scaled\n"
          "rows (two-sided, one-sided, equalities). Made by make_ill_conditioned.py.",
          *problem(30, 60, 1e9, rng))
    write(f"{out}/badly_scaled_rows.txt",
          "Badly scaled: dense H with condition number 1e8, rows (and their bounds) scaled by\n"
          "factors spread over 1e-6..1e6. Made by make_ill_conditioned.py.",
          *problem(40, 80, 1e8, rng, row_scale_decades=6.0))
    write(f"{out}/near_dependent_rows.txt",
          "Degenerate and ill-conditioned: H condition 1e6; 10 pairs of rows about 1e-9 rad apart\n"
          "(numerically dependent), with different bounds. Made by make_ill_conditioned.py.",
          *problem(24, 48, 1e6, rng, near_dependent_pairs=10))


if __name__ == "__main__":
    main()
