"""modyn from Python against the CLI and the library: the same numbers, bit for bit.

The CLI binary is taken from $MODYN_BIN, else target/release/modyn or target/debug/modyn (both
build the same library functions the extension calls).
"""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import modyn

ROOT = pathlib.Path(__file__).resolve().parents[3]
ARM = str(ROOT / "models" / "trttr-demining.toml")


def cli():
    for candidate in [os.environ.get("MODYN_BIN"), ROOT / "target/release/modyn", ROOT / "target/debug/modyn"]:
        if candidate and pathlib.Path(candidate).exists():
            return str(candidate)
    pytest.skip("no modyn binary built (cargo build)")


STATE = {
    "q": [0.1, 0.2, 0.05, 0.1, 0.3],
    "qd": [0.5, -0.25, 0.125, 0.75, -1.5],
    "qdd": [1.0, 2.0, -0.5, 0.25, 3.0],
}


def cli_eom():
    arm = modyn.load(ARM)
    pairs = []
    for name, q, qd, qdd in zip(arm.coordinates, STATE["q"], STATE["qd"], STATE["qdd"]):
        pairs += [f"{name}={q!r}", f"{name}_dot={qd!r}", f"{name}_ddot={qdd!r}"]
    out = subprocess.run(
        [cli(), "eom", ARM, "--at", ",".join(pairs), "--format", "json"], capture_output=True, text=True, check=True
    )
    return json.loads(out.stdout)


def same_as_printed(got, printed, scale):
    """Bit for bit where the CLI prints a number; where it prints 0 it has chopped rounding
    residue (report::table::chop, 1e-12 of the matrix's size) that Python returns as computed."""
    got, printed = np.asarray(got, dtype=float).ravel(), np.asarray(printed, dtype=float).ravel()
    for g, p in zip(got, printed):
        assert g == p or (p == 0.0 and abs(g) <= 1e-12 * scale), (g, p)


def test_the_numbers_are_the_clis_bit_for_bit():
    arm = modyn.load(ARM)
    doc = cli_eom()
    q, qd, qdd = (np.array(STATE[k]) for k in ("q", "qd", "qdd"))
    m = arm.mass_matrix(q)
    scale = np.max(np.abs(m)) * np.max(np.abs(qd))
    same_as_printed(arm.inverse_dynamics(q, qd, qdd), doc["tau"], np.max(np.abs(doc["tau"])))
    same_as_printed(m, doc["mass_matrix"], np.max(np.abs(m)))
    same_as_printed(arm.coriolis_matrix(q, qd), doc["coriolis_matrix"], scale)
    same_as_printed(arm.gravity(q), doc["gravity"], np.max(np.abs(doc["gravity"])))
    same_as_printed(arm.bias(q, qd), doc["bias"], np.max(np.abs(doc["bias"])))


def test_the_batch_equals_the_single_calls_and_forward_inverts_inverse():
    arm = modyn.load(ARM)
    rng = np.random.default_rng(7)
    q, qd, qdd = (rng.uniform(-1.0, 1.0, size=(64, arm.dof)) for _ in range(3))
    tau = arm.inverse_dynamics_batch(q, qd, qdd)
    assert tau.shape == (64, arm.dof)
    for k in range(64):
        assert tau[k].tolist() == arm.inverse_dynamics(q[k], qd[k], qdd[k]).tolist()
        back = arm.forward_dynamics(q[k], qd[k], tau[k])
        # a Cholesky solve against RNEA: rounding of M's condition number only
        assert np.max(np.abs(back - qdd[k])) < 1e-9


def test_a_bad_model_names_file_line_and_key(tmp_path):
    text = pathlib.Path(ARM).read_text().replace("mass_kg = ", "mass_kg = -", 1)
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    with pytest.raises(modyn.InputError) as e:
        modyn.load(str(bad))
    err = e.value
    assert isinstance(err, ValueError)
    assert err.file == str(bad)
    assert err.key.endswith("mass_kg")
    assert text.splitlines()[err.line - 1].lstrip().startswith("mass_kg = -")
    assert "positive" in err.message


def test_wrong_shapes_and_values_are_refused():
    arm = modyn.load(ARM)
    with pytest.raises(ValueError, match="expected 5 values"):
        arm.mass_matrix(np.zeros(3))
    with pytest.raises(ValueError, match="finite"):
        arm.gravity(np.array([0.0, np.nan, 0.0, 0.0, 0.0]))
    with pytest.raises(ValueError, match=r"\(N, 5\)"):
        arm.inverse_dynamics_batch(np.zeros((4, 3)), np.zeros((4, 3)), np.zeros((4, 3)))
    with pytest.raises(TypeError, match="vehicle"):
        modyn.load(str(ROOT / "models" / "articulated-inspection.toml"))


def test_lists_and_integer_arrays_are_taken_as_floats():
    arm = modyn.load(ARM)
    q = [0.1, 0.2, 0.05, 0.1, 0.3]
    assert arm.gravity(q).tolist() == arm.gravity(np.array(q)).tolist()
    assert arm.mass_matrix(np.zeros(5, dtype=int)).tolist() == arm.mass_matrix(np.zeros(5)).tolist()
