#!/usr/bin/env bash
# modyn beside SciPy on seed 001's case 2 (20 s, rtol 1e-6, atol 1e-8), measured in pairs: each
# round runs SciPy's solve_ivp (RK45, both wheel terms) and modyn's summary (Dormand-Prince 5(4))
# back to back, a few seconds apart, who goes first alternating. This machine's speed moves by
# up to 2x within minutes, and not by the same factor for an interpreter and for modyn's
# floating-point loop, so one sitting's ratio (bench/compare_scipy.sh) can be off either way;
# paired rounds show the spread. Prints, per wheel term, the median of the per-round ratios,
# their range, in how many rounds modyn reached 300x, each side's fastest round over the other's
# (best/best), and whether modyn was at least as accurate.
#   bench/pair_scipy.sh           10 rounds (about 3 minutes)
#   ROUNDS=20 REPS=9 ...          more rounds, more SciPy repetitions per round (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
bench/setup.sh
out=target/modyn-bench/pair-scipy
mkdir -p "$out"
rm -f "$out"/*.json
rounds=${ROUNDS:-10}
reps=${REPS:-5}
cargo bench --quiet --bench sim --no-run
scipy() {
    for mode in inertia appendix; do
        bench/.venv/bin/python bench/scipy_case2.py --wheel-energy "$mode" --repetitions "$reps" \
            > "$out/scipy-$mode-$1.json" 2> /dev/null
    done
}
mine() {
    MODYN_BENCH_SUMMARY_ONLY=1 cargo bench --quiet --bench sim > /dev/null 2>&1
    cp target/modyn-bench/case2.json "$out/modyn-$1.json"
}
for r in $(seq 1 "$rounds"); do
    if ((r % 2)); then { scipy "$r"; mine "$r"; }; else { mine "$r"; scipy "$r"; }; fi
done
bench/.venv/bin/python - "$out" "$rounds" <<'PY'
import json, pathlib, statistics, sys
out, rounds = pathlib.Path(sys.argv[1]), int(sys.argv[2])
ORDER = ["phi_b", "theta", "phi_b_dot", "theta_dot", "x", "y", "psi", "W"]
def vec(state):
    return [state[k] for k in ORDER] if isinstance(state, dict) else state
def err(y, ref):
    # max over the pose and eta components (not W) of |y - ref| / max(|ref|, 1), as compare_scipy.sh
    return max(abs(a - b) / max(abs(b), 1.0) for a, b in zip(vec(y)[:7], vec(ref)[:7]))
print(f"{'wheel':9} {'SciPy ms':>9} {'modyn ms':>9} {'ratio':>6} {'range':>9} {'>= 300x':>8} "
      f"{'best/best':>9} {'error SciPy / modyn':>20}")
for mode in ("inertia", "appendix"):
    sp = [json.loads((out / f"scipy-{mode}-{r}.json").read_text()) for r in range(1, rounds + 1)]
    me = [json.loads((out / f"modyn-{r}.json").read_text())[mode]["methods"]["dopri5"] for r in range(1, rounds + 1)]
    ratios = [s["median_s"] / m["median_s"] for s, m in zip(sp, me)]
    best = min(s["min_s"] for s in sp) / min(m["min_s"] for m in me)
    ref = sp[0]["reference_final_state"]
    e_sp, e_me = err(sp[0]["final_state"], ref), err(me[0]["final_state"], ref)
    print(f"{mode:9} {statistics.median(s['median_s'] for s in sp) * 1e3:9.2f} "
          f"{statistics.median(m['median_s'] for m in me) * 1e3:9.3f} {statistics.median(ratios):6.0f} "
          f"{min(ratios):4.0f}-{max(ratios):<4.0f} {sum(x >= 300 for x in ratios):>3} of {len(ratios):<2} "
          f"{best:9.0f} {e_sp:9.1e} / {e_me:.1e}{'' if e_me <= e_sp else ' LESS accurate'}")
print("ratio = SciPy's median over modyn's within each round, median over rounds; the ms columns are")
print("medians over rounds; best/best = SciPy's fastest solve over modyn's fastest integration;")
print("error = max relative final-state error against SciPy's DOP853 reference at rtol 1e-13")
PY
