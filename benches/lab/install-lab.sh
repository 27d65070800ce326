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
# shellcheck source=../../.ci/pinned-venv.sh
. "$here/../../.ci/pinned-venv.sh"
pinned_venv install-lab "$venv" "$here/requirements.txt"
"$venv/bin/python" -c 'import lab, downward' >&2 || {
  say "lab is installed but does not import"
  exit 1
}
say "lab $("$venv/bin/python" -c 'import lab; print(lab.__version__)') is ready"
echo "$venv/bin/python"
