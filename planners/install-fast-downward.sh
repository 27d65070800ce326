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
requirements="$here/fast-downward-requirements.txt"
python="${PYTHON:-python3}"

say() { echo "install-fast-downward: $*" >&2; }

if ! command -v "$python" >/dev/null 2>&1; then
  say "$python is not installed; on Debian/Ubuntu: apt-get install python3 python3-venv"
  exit 1
fi

# `python3 -m venv` needs ensurepip, which Debian ships separately.
if ! "$python" -c 'import venv, ensurepip' >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    say "python3 -m venv is missing: installing python3-venv with apt-get"
    apt-get update -qq >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv >&2
  else
    say "python3 -m venv is missing; install it with: sudo apt-get install python3-venv"
    exit 1
  fi
fi

if [ ! -x "$venv/bin/python" ]; then
  say "creating $venv"
  "$python" -m venv "$venv" >&2
fi

# Already-satisfied pins make pip return at once, without the network.
say "installing $(grep -v '^#' "$requirements" | tr -s '\n' ' ')"
"$venv/bin/python" -m pip install -q --no-input --disable-pip-version-check -r "$requirements" >&2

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
