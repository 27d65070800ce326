#!/usr/bin/env bash
# Coverage of satisficing configurations at 60 s per task, as in README.md
# (Performance, "Coverage of lama-first and armplan-sat"):
#
#   benches/coverage.sh select OUT   # the armplan-sat candidates, native, on
#                                    # the training half (odd IPC instances)
#   benches/coverage.sh final OUT    # lama-first in both backends on
#                                    # every task, one cell at a time
#
# Tasks: IPC blocksworld 1-102, depots 1-22, logistics 1-84, driverlog 1-20
# (from ARMPLAN_IPC_DIR), the bundled scenarios, and ten scenarios of
# `armplan generate` with 20-40 blocks and 3 arms. The training half is the
# odd-numbered IPC instances; the held-out half is everything else.
#
# Settings: ARMPLAN (the armplan binary, default target/release/armplan of
# CARGO_TARGET_DIR or the repository), FAST_DOWNWARD (for `final`),
# ARMPLAN_IPC_DIR, JOBS (cells in parallel for `select`, default 2: one
# core per cell on the 2-core machine; `final` runs one cell at a time).
set -euo pipefail
cd "$(dirname "$0")/.."

mode="${1:?usage: benches/coverage.sh select|final OUT}"
out="${2:?usage: benches/coverage.sh select|final OUT}"
armplan="${ARMPLAN:-${CARGO_TARGET_DIR:-target}/release/armplan}"
ipc="${ARMPLAN_IPC_DIR:?set ARMPLAN_IPC_DIR to the folder of IPC domains}"
mkdir -p "$out/generated"

# The generated scenarios: the same parameters give the same file.
generated=()
for blocks in 20 25 30 35 40; do
  for seed in 1 2; do
    file="$out/generated/b$blocks-s$seed.toml"
    "$armplan" generate --blocks "$blocks" --arms 3 --zones 4 --seed "$seed" -o "$file"
    generated+=("$file")
  done
done

# One domain's instances FIRST..LAST, every STEP-th (a domain file first,
# as `armplan compare` reads its tasks).
instances() {
  local domain="$1" first="$2" last="$3" step="$4"
  echo "$ipc/$domain/domain.pddl"
  for ((i = first; i <= last; i += step)); do
    echo "$ipc/$domain/instances/instance-$i.pddl"
  done
}

common=(--time-limit 60 --memory-limit 8000 --repeat 1)
case "$mode" in
  select)
    mapfile -t tasks < <(instances blocksworld 1 102 2; instances depots 1 22 2;
      instances logistics 1 84 2; instances driverlog 1 20 2)
    "$armplan" compare --backends native "${common[@]}" --jobs "${JOBS:-2}" \
      --search lama-first \
      --search 'let(hlm, eval_modify_costs(landmark_sum(lm_factory=lm_reasonable_orders_hps(lm_rhw()),pref=false),cost_type=one), let(hff, eval_modify_costs(ff(),cost_type=one), lazy(alt([single(hff), single(hff, pref_only=true), single(hlm), single(hlm, pref_only=true), type_based([hff, g()])], boost=1000), preferred=[hff,hlm], cost_type=one, reopen_closed=false)))' \
      --search 'bfws()' \
      --search 'lazy_greedy([ff(), goalcount()], preferred=[ff()])' \
      --csv "$out/select.csv" "${tasks[@]}" | tee "$out/select.md"
    ;;
  final)
    mapfile -t tasks < <(instances blocksworld 1 102 1; instances depots 1 22 1;
      instances logistics 1 84 1; instances driverlog 1 20 1)
    "$armplan" compare --backends native,fast-downward "${common[@]}" \
      --search lama-first \
      --csv "$out/final.csv" --plot "$out/final" \
      scenarios/*.toml "${generated[@]}" "${tasks[@]}" | tee "$out/final.md"
    ;;
  *)
    echo "benches/coverage.sh: unknown mode $mode (select or final)" >&2
    exit 2
    ;;
esac
