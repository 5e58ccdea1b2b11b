#!/usr/bin/env bash
# modyn's symbolic derivation of the TRTTR equations beside SymPy's LagrangesMethod on the same
# chain (../shared/bench/anchors/sympy_lagrange.py, variant "general": full 3-D placements and
# centres of mass, diagonal inertias — the parametrisation of models/trttr.toml).
#
# Runs `cargo bench --bench symbolic` (unless MODYN_BENCH_DONE=1 and target/modyn-bench/symbolic.txt
# exists), then SymPy (`--repeat ${REPEAT:-3}`), and prints both medians and the ratios:
#   derive:          SymPy's derive_total (kinematics + Lagrangian + equations + M + forcing)
#   derive+simplify: the same plus simplify(M) — modyn's canonical form is its simplification,
#                    so this is the like-for-like figure.
# Python: the first of bench/.venv-sympy, bench/.venv, python3 that imports sympy and numpy (the
# anchor lambdifies with numpy); if none does,
# bench/.venv-sympy is created and both installed into it with pip.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
anchors="${ANCHORS:-$root/../shared/bench/anchors}"
[[ -f "$anchors/sympy_lagrange.py" ]] || anchors=/work/shared/bench/anchors
result="$root/target/modyn-bench/symbolic.txt"

python=""
for p in "$here/.venv-sympy/bin/python" "$here/.venv/bin/python" "$(command -v python3 || true)"; do
    if [[ -x "$p" ]] && "$p" -c "import sympy, numpy" 2>/dev/null; then python="$p"; break; fi
done
if [[ -z "$python" ]]; then
    python3 -m venv "$here/.venv-sympy"
    "$here/.venv-sympy/bin/pip" install --quiet "sympy==1.14.0" "numpy==2.4.6"
    python="$here/.venv-sympy/bin/python"
fi

if [[ "${MODYN_BENCH_DONE:-0}" != 1 || ! -f "$result" ]]; then
    (cd "$root" && cargo bench --bench symbolic)
fi
modyn_ms="$(awk '$1 == "modyn/symbolic/trttr/derive_ms" { print $2 }' "$result")"

sympy_out="$("$python" "$anchors/sympy_lagrange.py" --variant general --repeat "${REPEAT:-3}")"
echo "$sympy_out"
derive_s="$(awk '$1 == "sympy/general/derive_total" { print $2 }' <<<"$sympy_out")"
simplify_s="$(awk '$1 == "sympy/general/simplify_M" { print $2 }' <<<"$sympy_out")"

awk -v m="$modyn_ms" -v d="$derive_s" -v s="$simplify_s" 'BEGIN {
    printf "modyn/symbolic/trttr/derive_ms %s\n", m
    printf "sympy/general/derive_ms %.1f\nsympy/general/derive_simplify_ms %.1f\n", d * 1e3, (d + s) * 1e3
    printf "ratio/derive %.0f\nratio/derive_simplify %.0f\n", d * 1e3 / m, (d + s) * 1e3 / m
}'
