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
# shellcheck source=../../.ci/pinned-venv.sh
. "$here/../../.ci/pinned-venv.sh"
pinned_venv install-typst "$venv" "$here/typst-requirements.txt"

if ! "$venv/bin/python" -c 'import typst' >/dev/null 2>&1; then
  say "the typst module does not import from $venv"
  exit 1
fi
say "typst $("$venv/bin/python" -c 'import importlib.metadata as m; print(m.version("typst"))') is ready"
echo "$venv/bin/python"
