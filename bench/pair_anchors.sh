#!/usr/bin/env bash
# The issue's four chain algorithms (inverse dynamics, mass matrix, forward dynamics, Coriolis
# matrix) beside Pinocchio and MuJoCo, measured in pairs: each round runs, for one model after
# another, Pinocchio's two builds, MuJoCo and modyn back to back (a few seconds apart), and takes
# the ratio of that round. This machine's speed moves by up to 2x within minutes, so ratios
# between runs minutes apart (bench/compare_anchors.sh's rounds) can disagree; paired ratios
# only see what changes within seconds. Prints, per model and algorithm, the median ratio over
# the rounds, its range, and in how many rounds modyn was at least as fast.
#   bench/pair_anchors.sh                 10 rounds of 3 x 200 000 calls per algorithm
#   ROUNDS=20 CALLS=100000 REPS=3 ...     more or shorter rounds
# Needs the anchors built once (bench/compare_anchors.sh does it, or this script on first use).
set -euo pipefail
cd "$(dirname "$0")/.."
out=target/modyn-bench
mkdir -p "$out" target/anchors
[[ -d target/anchors/anchors ]] || cp -r ../shared/bench/anchors target/anchors/
anchors=target/anchors/anchors
if [[ ! -x $anchors/build/pin_lib || ! -f $anchors/models/r6.xml ]]; then
    (cd "$anchors" && ./run.sh --quick --wall --models trttr) > /dev/null
fi
rounds=${ROUNDS:-10}
calls=${CALLS:-200000}
reps=${REPS:-3}
cargo bench --quiet --bench dynamics --no-run
log="$out/pairs.txt"
: > "$log"
flags=(--calls "$calls" --reps "$reps" --clock wall)
others() {
    "$anchors/build/pin_hdr_native" "${flags[@]}" --only rnea,crba,aba,coriolis_matrix \
        --prefix "pinocchio-hdr-native/$1" "$anchors/models/$1.txt"
    "$anchors/build/pin_lib" "${flags[@]}" --only rnea,crba,aba,coriolis_matrix \
        --prefix "pinocchio-lib/$1" "$anchors/models/$1.urdf"
    "$anchors/build/mj_bench" "${flags[@]}" --only rnea_pipeline,crba_pipeline,fd_pipeline \
        --prefix "mujoco/$1" "$anchors/models/$1.xml"
}
mine() {
    MODYN_BENCH_MODEL=$1 MODYN_BENCH_ONLY=rnea,crba,forward,coriolis_matrix MODYN_BENCH_CALLS=$calls \
        MODYN_BENCH_REPS=$reps cargo bench --quiet --bench dynamics
}
for r in $(seq 1 "$rounds"); do
    for m in trttr trttrr r6; do
        # who goes first alternates, so that neither side always follows the other's load
        if ((r % 2)); then { others $m; mine $m; }; else { mine $m; others $m; }; fi 2> /dev/null |
            sed "s/^/$r /" >> "$log"
    done
done
python3 - "$log" "$rounds" <<'PY'
import statistics, sys
log, rounds = sys.argv[1], int(sys.argv[2])
ns = {}  # (round, tool, model, algorithm) -> ns per call
for line in open(log):
    parts = line.split()
    if len(parts) == 3 and parts[1].count("/") == 2:
        tool, model, alg = parts[1].split("/")
        ns[(int(parts[0]), tool, model, alg)] = float(parts[2])
same = {"rnea": ["rnea", "rnea_pipeline"], "crba": ["crba", "crba_pipeline"],
        "forward": ["aba", "fd_pipeline"], "coriolis_matrix": ["coriolis_matrix"]}
print(f"{'model':7} {'algorithm':16} {'modyn ns':>9} {'fastest other':>30} {'ratio':>6} {'range':>11} "
      f"{'rounds >= 1':>11} {'best/best':>9}")
for model in ("trttr", "trttrr", "r6"):
    for alg, names in same.items():
        ratios, mine, theirs = [], [], {}
        for r in range(1, rounds + 1):
            others = [(v, f"{t} {a}") for (rr, t, m, a), v in ns.items() if rr == r and t != "modyn" and m == model and a in names]
            me = ns.get((r, "modyn", model, alg))
            if others and me:
                best, name = min(others)
                ratios.append(best / me)
                mine.append(me)
                theirs[name] = theirs.get(name, 0) + 1
        if ratios:
            usual = max(theirs, key=theirs.get)
            wins = sum(x >= 1.0 for x in ratios)
            # each tool's fastest round: what it does when the machine is least loaded
            best_other = min(v for (rr, t, m, a), v in ns.items() if t != "modyn" and m == model and a in names)
            print(f"{model:7} {alg:16} {statistics.median(mine):9.1f} {usual:>30} {statistics.median(ratios):6.2f} "
                  f"{min(ratios):5.2f}-{max(ratios):4.2f} {wins:>5} of {len(ratios)} {best_other / min(mine):9.2f}")
print("ratio = fastest other / modyn within each round (> 1: modyn is faster), median over rounds;")
print("fastest other = the tool most often fastest; modyn ns = median over rounds;")
print("best/best = the other tools' fastest round over modyn's fastest round")
PY
