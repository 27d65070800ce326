#!/usr/bin/env bash
# Installs Typst, the report's typesetter, into a virtual environment beside
# this script (docs/report/.venv, ignored by git) and prints the absolute
# path of that environment's Python on the last line of stdout; the
# compiler is `"$python" -m typst` or the `typst` module's `compile`.
#
# Idempotent: a second run reuses the environment and only checks that the
# pinned requirement is installed. Progress goes to stderr so that
#   TYPST_PYTHON="$(docs/report/install-typst.sh)"
# captures just the path.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
venv="$here/.venv"
requirements="$here/typst-requirements.txt"
python="${PYTHON:-python3}"

say() { echo "install-typst: $*" >&2; }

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

if ! "$venv/bin/python" -c 'import typst' >/dev/null 2>&1; then
  say "the typst module does not import from $venv"
  exit 1
fi
say "typst $("$venv/bin/python" -c 'import importlib.metadata as m; print(m.version("typst"))') is ready"
echo "$venv/bin/python"
