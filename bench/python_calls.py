"""modyn from Python (issue 18): the per-call time of `inverse_dynamics` on TRTTR and a batch of
10^6 states through `inverse_dynamics_batch`, best of rounds. Run from the repository root with
the package installed in release (`pip install ./crates/modyn-py`, or `maturin develop --release`
in crates/modyn-py):

    python bench/python_calls.py
"""

import time

import numpy as np

import modyn

arm = modyn.load("models/trttr-demining.toml")
rng = np.random.default_rng(1)
N = 1_000_000
Q, QD, QDD = (rng.uniform(-1.0, 1.0, size=(N, arm.dof)) for _ in range(3))
best = min(
    (lambda t0: (arm.inverse_dynamics_batch(Q, QD, QDD), time.perf_counter() - t0)[1])(time.perf_counter())
    for _ in range(5)
)
print(f"inverse_dynamics_batch, {N} states: best of 5 {best:.3f} s ({best / N * 1e9:.0f} ns per state)")
q, qd, qdd = Q[0], QD[0], QDD[0]
calls = 200_000
rounds = []
for _ in range(5):
    t0 = time.perf_counter()
    for _ in range(calls):
        arm.inverse_dynamics(q, qd, qdd)
    rounds.append((time.perf_counter() - t0) / calls)
print(f"inverse_dynamics, one state: best of 5 {min(rounds) * 1e9:.0f} ns per call")
