#!/usr/bin/env python3
"""Work against accuracy of other 5(4) pairs and step-size controllers on case 2.

Not a timing: it counts right-hand-side evaluations and measures the final-state
error against SciPy's DOP853 reference at rtol 1e-13, for the question "would
another method or controller take fewer evaluations at the same tolerances and
at least the same accuracy?" (bench/README.md, "What bounds the ratio").

It integrates scipy_case2.py's right-hand side with a plain-Python embedded
Runge-Kutta loop that follows modyn's Dopri5 (Hairer's DOPRI5): the same
initial step, root-mean-square error norm on atol + rtol max(|y0|, |y1|),
FSAL, and the controller h_new = h * 0.9 * err_old^k2 / err^k1 within
[0.2, 10] h (not above h right after a rejection). With Dormand-Prince's
tableau and Hairer's gains (k1 = 0.17, k2 = 0.04) it reproduces modyn's
counts exactly (9128 evaluations, 329 rejections in inertia mode), which
checks the loop.

Compared: Dormand-Prince 5(4) and Tsitouras 5(4) (Comput. Math. Appl. 62
(2011) 770-775; its error weights b - b_hat sum to zero,
which checks them), each with Hairer's gains and with the gains given by
--gains K1,K2 (repeatable).

    bench/setup.sh && bench/.venv/bin/python bench/rk_pairs.py
    bench/.venv/bin/python bench/rk_pairs.py --gains 0.12,0.08 --gains 0.4,0.2
"""

from __future__ import annotations

import argparse
import math

import numpy as np
from scipy.integrate import solve_ivp

import scipy_case2 as case2

DORMAND_PRINCE = {
    "c": [0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1, 1],
    "a": [
        [],
        [1 / 5],
        [3 / 40, 9 / 40],
        [44 / 45, -56 / 15, 32 / 9],
        [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
        [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656],
        [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
    ],
    "e": [71 / 57600, 0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40],
}


def tsitouras() -> dict:
    c = [0, 0.161, 0.327, 0.9, 0.9800255409045097, 1, 1]
    b = [0.09646076681806523, 0.01, 0.4798896504144996, 1.379008574103742,
         -3.290069515436081, 2.324710524099774]
    rows = [
        [],
        [0.3354806554923570],
        [-6.359448489975075, 4.362295432869581],
        [-11.74888356406283, 7.495539342889836, -0.09249506636175525],
        [-12.92096931784711, 8.159367898576159, -0.071584973281401, -0.02826905039406838],
    ]
    # a_i1 = c_i - sum of the others (row sums equal c)
    a = [[], [c[1]]] + [[c[i + 1] - sum(r)] + r for i, r in enumerate(rows[1:], start=1)] + [b]
    e = [-0.001780011052226, -0.000816434459657, 0.007880878010262, -0.144711007173263,
         0.582357165452555, -0.458082105929187, 1 / 66]
    return {"c": c, "a": a, "e": e}


def integrate(tableau, f, y0, t_end, rtol, atol, k1_gain, k2_gain):
    """Final state, evaluations and rejections of one adaptive run."""
    c, a, e = tableau["c"], tableau["a"], tableau["e"]
    y, t = np.array(y0, dtype=float), 0.0
    k1 = np.array(f(t, y))
    scale0 = atol + rtol * np.abs(y)
    d0, d1 = (math.sqrt(np.mean((v / scale0) ** 2)) for v in (y, k1))
    h0 = 1e-6 if min(d0, d1) < 1e-10 else 0.01 * d0 / d1
    d2 = math.sqrt(np.mean(((np.array(f(t + h0, y + h0 * k1)) - k1) / scale0) ** 2)) / h0
    h = min(100 * h0, max(1e-6, h0 * 1e-3) if max(d1, d2) <= 1e-15 else (0.01 / max(d1, d2)) ** 0.2)
    nfev, rejected, err_old, last_rejected = 2, 0, 1e-4, False
    while True:
        last = t + 1.01 * h >= t_end
        if last:
            h = t_end - t
        k = [k1]
        for i in range(1, 7):
            k.append(np.array(f(t + c[i] * h, y + h * sum(a[i][j] * k[j] for j in range(i)))))
        nfev += 6
        y1 = y + h * sum(a[6][j] * k[j] for j in range(6))
        scale = atol + rtol * np.maximum(np.abs(y), np.abs(y1))
        err = math.sqrt(np.mean((h * sum(e[j] * k[j] for j in range(7)) / scale) ** 2))
        if err > 1:
            rejected += 1
            last_rejected = True
            h *= max(0.2, 0.9 / err**k1_gain)
            continue
        fac = 10.0 if err == 0 else min(10.0, max(0.2, 0.9 * err_old**k2_gain / err**k1_gain))
        if last_rejected:
            fac = min(fac, 1.0)
        err_old, last_rejected = max(err, 1e-4), False
        t, y, k1 = t + h, y1, k[6]
        if last:
            return y, nfev, rejected
        h *= fac


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--gains", action="append", default=[], metavar="K1,K2",
                    help="controller gains err^-K1 err_old^K2 besides Hairer's 0.17,0.04")
    ap.add_argument("--rtol", type=float, action="append", help="default: 1e-6 and 1e-7")
    args = ap.parse_args()
    gains = [(0.17, 0.04)] + [tuple(float(x) for x in g.split(",")) for g in args.gains]
    rtols = args.rtol or [1e-6, 1e-7]
    print(f"{'wheel':9s} {'rtol':>6s} {'pair':16s} {'gains':>11s} {'RHS evals':>9s} {'rejected':>8s} {'error':>9s}")
    for mode in ("inertia", "appendix"):
        f = case2.make_rhs(case2.wheel_coefficient(mode))
        ref = solve_ivp(f, (0, case2.T_END), case2.Y0, method="DOP853", rtol=1e-13, atol=1e-15).y[:, -1]
        for rtol in rtols:
            for name, tableau in (("Dormand-Prince", DORMAND_PRINCE), ("Tsitouras", tsitouras())):
                for k1_gain, k2_gain in gains:
                    y, nfev, rejected = integrate(tableau, f, case2.Y0, case2.T_END, rtol, rtol * 1e-2, k1_gain, k2_gain)
                    err = max(abs(y[i] - ref[i]) / max(abs(ref[i]), 1.0) for i in range(len(y)))
                    print(f"{mode:9s} {rtol:6.0e} {name:16s} {k1_gain:5.2f},{k2_gain:5.2f} {nfev:9d} {rejected:8d} {err:9.2e}")


if __name__ == "__main__":
    main()
