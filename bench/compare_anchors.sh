#!/usr/bin/env bash
# modyn's chain algorithms beside Pinocchio and MuJoCo (../shared/bench/anchors), in one sitting,
# both on the wall clock. First use copies the anchors into target/ and builds them (5-10 min).
#   bench/compare_anchors.sh            full runs (about 15 minutes a round)
#   ANCHORS_QUICK=1 bench/compare_anchors.sh   the anchors' --quick run (about 5 minutes a round)
#   ROUNDS=3 ...                        rounds of (anchors, modyn), default 2: this machine's speed
#                                       changes by up to 2x within minutes, so a ratio is only
#                                       trusted where the rounds agree
set -euo pipefail
cd "$(dirname "$0")/.."
out=target/modyn-bench
mkdir -p "$out" target/anchors
[[ -d target/anchors/anchors ]] || cp -r ../shared/bench/anchors target/anchors/
rounds=${ROUNDS:-2}
for r in $(seq 1 "$rounds"); do
    (cd target/anchors/anchors && ./run.sh --wall ${ANCHORS_QUICK:+--quick}) > "$out/anchors-$r.txt"
    cargo bench --quiet --bench dynamics > "$out/dynamics-stdout.txt"
    cp "$out/dynamics.txt" "$out/dynamics-$r.txt"
done
python3 - "$out" "$rounds" <<'PY'
import sys
def read(path):
    d = {}
    for line in open(path):
        parts = line.split()
        if len(parts) == 2 and parts[0].count("/") == 2:
            d[parts[0]] = float(parts[1])
    return d
out, rounds = sys.argv[1], int(sys.argv[2])
runs = [(read(f"{out}/anchors-{r}.txt"), read(f"{out}/dynamics-{r}.txt")) for r in range(1, rounds + 1)]
# modyn's algorithm -> the anchors' names for the same computation
same = {
    "rnea": ["rnea", "rnea_pipeline"],
    "crba": ["crba", "crba_pipeline"],
    "forward": ["aba", "fd_pipeline"],
    "coriolis_matrix": ["coriolis_matrix"],
    "nle": ["nle"],
    "gravity": ["gravity"],
    "kinetic_energy": ["kinetic_energy"],
    "potential_energy": ["potential_energy"],
}
heads = " ".join(f"{'round ' + str(r):>8}" for r in range(1, rounds + 1))
print(f"{'model':7} {'algorithm':17} {'modyn ns':>9} {'fastest other (round 1)':>36} {heads}")
for key, ns in sorted(runs[0][1].items()):
    _, model, alg = key.split("/")
    if model.startswith("serial-"):
        continue
    ratios, first = [], None
    for anchors, modyn in runs:
        others = [(v, k) for k, v in anchors.items() if k.split("/")[1] == model and k.split("/")[2] in same.get(alg, [])]
        if others and key in modyn:
            best, name = min(others)
            first = first or name
            ratios.append(f"{best / modyn[key]:8.2f}")
    if first:
        label = first.split('/')[0] + ' ' + first.split('/')[2]
        print(f"{model:7} {alg:17} {ns:9.1f} {label:>36} {' '.join(ratios)}")
print("ratio = fastest other / modyn in each round (> 1: modyn is faster); modyn ns from round 1")
PY
