"""A notebook-style tour of modyn from Python: load seed 000's TRTTR arm, evaluate its equations
of motion, push a whole trajectory through inverse dynamics in one call, and plot the drives'
torques (matplotlib, if installed).

    pip install ./crates/modyn-py matplotlib
    python examples/python/chain_dynamics.py
"""

import numpy as np

import modyn

arm = modyn.load("models/trttr-demining.toml")
print(f"{arm.name}: {arm.dof} coordinates {arm.coordinates}")

# the equations of motion at one state: M(q) q̈ + C(q, q̇) q̇ + g(q) = τ
q = np.array([0.2, 0.5, 0.1, 0.05, 0.3])
qd = np.array([0.1, 0.75, 0.0, 0.05, 0.0])
M, C, g = arm.mass_matrix(q), arm.coriolis_matrix(q, qd), arm.gravity(q)
print("M(q) diagonal:", np.round(np.diag(M), 4))
print("g(q):", np.round(g, 4))

# a 2 s move of every module along a sine, 2001 samples, through RNEA in one call
t = np.linspace(0.0, 2.0, 2001)
amplitude = np.array([0.25, 0.8, 0.15, 0.07, 0.3])
w = np.pi / 2.0
Q = amplitude * np.sin(w * t)[:, None]
QD = amplitude * w * np.cos(w * t)[:, None]
QDD = -amplitude * w * w * np.sin(w * t)[:, None]
tau = arm.inverse_dynamics_batch(Q, QD, QDD)
print("peak |τ| per drive:", {n: round(float(v), 3) for n, v in zip(arm.coordinates, np.abs(tau).max(axis=0))})

# forward dynamics gives the accelerations back
back = arm.forward_dynamics(Q[1000], QD[1000], tau[1000])
print("max |q̈ − FD(τ)| at t = 1 s:", float(np.abs(back - QDD[1000]).max()))

try:
    import matplotlib.pyplot as plt
except ImportError:
    print("(install matplotlib for the plot)")
else:
    fig, ax = plt.subplots(figsize=(8, 4))
    for k, name in enumerate(arm.coordinates):
        ax.plot(t, tau[:, k], label=name)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("force [N] or torque [N·m]")
    ax.legend()
    fig.tight_layout()
    fig.savefig("chain_dynamics.png", dpi=120)
    print("wrote chain_dynamics.png")
