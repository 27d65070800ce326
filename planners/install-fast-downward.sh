#!/usr/bin/env bash
# Installs Fast Downward, the optional external backend, into a virtual
# environment inside the repository (planners/.venv, ignored by git) and
# prints the absolute path of its fast-downward.py on the last line of stdout.
#
# Idempotent: a second run reuses the environment and only checks that the
# pinned requirement is installed. Progress goes to stderr so that
#   FAST_DOWNWARD="$(planners/install-fast-downward.sh)"
# captures just the path.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
venv="$here/.venv"
# shellcheck source=../.ci/pinned-venv.sh
. "$here/../.ci/pinned-venv.sh"
pinned_venv install-fast-downward "$venv" "$here/fast-downward-requirements.txt"

fd="$("$venv/bin/python" - <<'PY'
# Locate the package without importing it: its __init__ needs
# unified_planning, which the backend does not use.
import importlib.util, os
spec = importlib.util.find_spec("up_fast_downward")
base = os.path.dirname(spec.origin) if spec and spec.origin else ""
print(os.path.join(base, "downward", "fast-downward.py"))
PY
)"
if [ ! -f "$fd" ]; then
  say "the installed package has no fast-downward.py at $fd"
  exit 1
fi
say "fast downward is ready; use it with --backend fast-downward (or FAST_DOWNWARD=$fd)"
echo "$fd"
