#!/usr/bin/env bash
# Installs Lab (Fast Downward's experiment framework, PyPI `lab`, pinned in
# requirements.txt) into a virtual environment beside this script
# (benches/lab/.venv, ignored by git) and prints the absolute path of its
# Python on the last line of stdout, so that
#   LAB_PYTHON="$(benches/lab/install-lab.sh)"
# captures just the path. Idempotent, like planners/install-fast-downward.sh;
# progress goes to stderr.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
venv="$here/.venv"
requirements="$here/requirements.txt"
python="${PYTHON:-python3}"

say() { echo "install-lab: $*" >&2; }

if ! command -v "$python" >/dev/null 2>&1; then
  say "$python is not installed; on Debian/Ubuntu: apt-get install python3 python3-venv"
  exit 1
fi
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
say "installing $(grep -v '^#' "$requirements" | tr -s '\n' ' ')"
"$venv/bin/python" -m pip install -q --no-input --disable-pip-version-check -r "$requirements" >&2
"$venv/bin/python" -c 'import lab, downward' >&2 || {
  say "lab is installed but does not import"
  exit 1
}
say "lab $("$venv/bin/python" -c 'import lab; print(lab.__version__)') is ready"
echo "$venv/bin/python"
