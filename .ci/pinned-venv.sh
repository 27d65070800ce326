# Shared by the install scripts (planners/install-fast-downward.sh,
# docs/report/install-typst.sh, benches/lab/install-lab.sh), which source
# it: a Python virtual environment with pinned requirements.
#
#   pinned_venv NAME VENV REQUIREMENTS
#
# makes VENV with $PYTHON (default python3) unless it exists, and installs
# the pins of the file REQUIREMENTS into it; already-satisfied pins make
# pip return at once, without the network. A missing `python3 -m venv` is
# installed with apt-get when running as root, else the message says how.
# Progress goes to stderr, each line prefixed with NAME (see `say`), so
# that the scripts' stdout stays the one path they print. Exits on failure
# (the scripts run with `set -euo pipefail`).

# Prints a progress line of the install script NAME (the first argument
# of `pinned_venv`) on stderr.
say() { echo "${pinned_venv_name:-install}: $*" >&2; }

pinned_venv() {
  pinned_venv_name="$1"
  local venv="$2" requirements="$3" python="${PYTHON:-python3}"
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
  say "installing $(grep -v '^#' "$requirements" | tr -s '\n' ' ')"
  "$venv/bin/python" -m pip install -q --no-input --disable-pip-version-check -r "$requirements" >&2
}
