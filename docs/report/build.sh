#!/usr/bin/env bash
# Builds the technical report, docs/report/report.pdf, from real runs.
#
#   docs/report/build.sh                         measure, then compile
#   docs/report/build.sh --from-data [--out PDF]  compile from the committed data only
#
# Measuring writes every number the report shows into docs/report/data/raw/
# (outputs of the release binary) and the figures into docs/report/figures/;
# both modes then make the display-ready tables (data/tables/, by
# tools/summarise.py, from data/raw/ only) and compile;
# report.typ only includes those files, so the committed PDF, data and
# figures always belong together. Fast Downward comes from FAST_DOWNWARD or
# planners/install-fast-downward.sh, Typst from install-typst.sh.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
data="$here/data"
figures="$here/figures"
say() { echo "build-report: $*" >&2; }

from_data=0
pdf="$here/report.pdf"
while [ $# -gt 0 ]; do
  case "$1" in
    --from-data) from_data=1 ;;
    --out) pdf="$(realpath -m "${2:?--out needs a file}")"; shift ;;
    *) say "usage: docs/report/build.sh [--from-data] [--out PDF]"; exit 2 ;;
  esac
  shift
done

# --- what is measured: every list the report draws from is here ----------
# Every bundled scenario is compared (native and Fast Downward, the
# assignment's extension-8 configurations). Optimal configurations first.
compare_scenarios=("$repo"/scenarios/*.toml)
configs=('astar(blind())' 'astar(hmax())' 'astar(lmcut())' 'lazy_greedy([ff()], preferred=[ff()])')
compare_limit=20
# The scaling series: `armplan generate` over blocks x arms x seeds.
scaling_blocks=(4 6 8 10 12 14 16 18)
scaling_arms=(1 2 3)
scaling_seeds=(1 2 3)
scaling_zones=3
scaling_configs=('astar(lmcut())' 'lazy_greedy([ff()], preferred=[ff()])')
scaling_limit=10
# Window screenshots: NAME:SCENARIO:AFTER[:VIEW] (AFTER as `gui --after`,
# or empty; VIEW as `gui --view`, the Goal tab when omitted).
screenshots=(
  "start:five-blocks-two-arms:"
  "step:five-blocks-two-arms:plan,step"
  "done:five-blocks-two-arms:plan,execute"
  "schedule:large-warehouse:plan,execute:schedule"
  "compare:five-blocks-two-arms:compare:compare"
  "hanoi:tower-of-hanoi:plan"
  "warehouse:large-warehouse:plan,execute"
  "forbidden:forbidden-zones:"
)
# The appendix problem and plan.
appendix_scenario=five-blocks-two-arms

measure() {
  export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$repo/target}"
  say "building the release binary"
  (cd "$repo" && cargo build --release --quiet)
  armplan="$CARGO_TARGET_DIR/release/armplan"
  if [ -z "${FAST_DOWNWARD:-}" ]; then
    FAST_DOWNWARD="$("$repo/planners/install-fast-downward.sh")"
  fi
  export FAST_DOWNWARD
  rm -rf "$data" "$figures"
  mkdir -p "$data/raw" "$data/tables" "$figures"
  local tmp
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' RETURN

  say "machine, date and commit"
  local fd_python
  fd_python="$(dirname "$(dirname "$(dirname "$(dirname "$(dirname "$(dirname "$FAST_DOWNWARD")")")")")")/bin/python"
  {
    echo "date_utc,$(date -u +%Y-%m-%dT%H:%MZ)"
    echo "epoch,$(date -u +%s)"
    echo "commit,$(cd "$repo" && git rev-parse --short=10 HEAD)"
    if [ -n "$(cd "$repo" && git status --porcelain --untracked-files=no -- . ':!docs/report')" ]; then
      echo "tree,with uncommitted changes"
    else
      echo "tree,clean"
    fi
    echo "cpu,\"$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')\""
    echo "cores,$(nproc)"
    echo "memory_gb,$(awk '/MemTotal/ {printf "%.1f", $2/1048576}' /proc/meminfo)"
    echo "os,\"$(uname -sr)\""
    echo "rustc,\"$(rustc --version | cut -d' ' -f2)\""
    echo "load,$(cut -d' ' -f1 /proc/loadavg)"
    echo "compare_limit_s,$compare_limit"
    echo "scaling_limit_s,$scaling_limit"
    echo "scaling_zones,$scaling_zones"
    echo "fast_downward,\"$("$fd_python" -c 'import importlib.metadata as m; print("up-fast-downward " + m.version("up-fast-downward"))' 2>/dev/null || echo unknown)\""
  } > "$data/raw/meta.csv"

  say "module structure (cargo metadata and mod declarations)"
  python3 "$here/tools/modules.py" "$repo" > "$data/raw/modules.json"

  say "native vs fast downward on ${#compare_scenarios[@]} scenarios, ${#configs[@]} configurations"
  local args=()
  for c in "${configs[@]}"; do args+=(--search "$c"); done
  (cd "$tmp" && "$armplan" compare --backends native,fast-downward "${args[@]}" \
    --time-limit "$compare_limit" --csv "$data/raw/compare.csv" --plot "$tmp/compare" \
    "${compare_scenarios[@]}" > "$data/raw/compare.md" 2> "$tmp/compare.err") ||
    { cat "$tmp/compare.err" >&2; exit 1; }
  cp "$tmp/compare-time-native-vs-fast-downward.png" "$figures/compare-time.png"

  say "scaling series"
  local series=()
  for b in "${scaling_blocks[@]}"; do
    for a in "${scaling_arms[@]}"; do
      for s in "${scaling_seeds[@]}"; do
        "$armplan" generate --blocks "$b" --arms "$a" --zones "$scaling_zones" --seed "$s" -o "$tmp/gen-b$b-a$a-s$s.toml"
        series+=("$tmp/gen-b$b-a$a-s$s.toml")
      done
    done
  done
  args=()
  for c in "${scaling_configs[@]}"; do args+=(--search "$c"); done
  (cd "$tmp" && "$armplan" compare --backends native "${args[@]}" --time-limit "$scaling_limit" \
    --csv "$data/raw/scaling.csv" "${series[@]}" > /dev/null 2> "$tmp/scaling.err") ||
    { cat "$tmp/scaling.err" >&2; exit 1; }

  say "edge cases"
  # Each: the command as a user types it, its output, its exit code.
  edge() {
    local name="$1"; shift
    local rc=0
    (cd "$repo" && "$armplan" "$@" > "$tmp/edge.out" 2>&1) || rc=$?
    {
      printf '$ armplan'
      printf " %q" "$@"
      printf '\n'
      cat "$tmp/edge.out"
      echo "(exit code $rc)"
    } > "$data/raw/edge-$name.txt"
  }
  edge refused-goal run --scenario tests/data/bad_scenarios/goal-fragile.toml
  edge unreachable-goal run --scenario tests/data/bad_scenarios/goal-unreachable-zone.toml
  edge bad-bytes plan tests/data/bytes/latin1-domain.pddl tests/data/bytes/bad/latin1-outside-comment.pddl --search 'astar(blind())' --plan-file /dev/null
  edge bad-scenario run --scenario tests/data/bad_scenarios/unknown-zone.toml
  edge time-limit run --scenario scenarios/large-warehouse.toml --search 'astar(blind())' --time-limit 5
  edge refused-plan run --scenario tests/data/assignment_problem_two_arms.pddl --plan tests/data/assignment_two_arms.plan

  say "appendix: problem.pddl and its plan"
  "$armplan" extract --scenario "$repo/scenarios/$appendix_scenario.toml" -o "$data/raw/problem.pddl"
  (cd "$tmp" && "$armplan" plan "$repo/domain.pddl" "$data/raw/problem.pddl" --search 'astar(lmcut())' \
    --plan-file "$data/raw/plan.txt" > "$data/raw/plan-log.txt")
  (cd "$repo" && "$armplan" run --scenario "scenarios/$appendix_scenario.toml" > "$data/raw/run.txt")

  say "screenshots under xvfb-run"
  local shot name scenario after view
  for shot in "${screenshots[@]}"; do
    IFS=: read -r name scenario after view <<< "$shot"
    args=(gui --scenario "$repo/scenarios/$scenario.toml" --screenshot "$figures/shot-$name.png")
    [ -n "$after" ] && args+=(--after "$after")
    [ -n "$view" ] && args+=(--view "$view")
    xvfb-run -a -s "-screen 0 1280x800x24" "$armplan" "${args[@]}" > /dev/null
  done

}

compile() {
  local python
  python="$("$here/install-typst.sh")"
  say "compiling report.typ"
  "$python" "$here/tools/compile.py" "$here/report.typ" "$pdf" "$repo" "$data/raw/meta.csv"
  say "wrote $pdf"
}

if [ "$from_data" = 0 ]; then
  measure
fi
# The tables are a function of the raw measurements, remade every time.
say "tables"
python3 "$here/tools/summarise.py" "$data"
compile
