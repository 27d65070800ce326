#!/usr/bin/env bash
# Films the demo under Xvfb: the README's GIF (docs/demo.gif, the default
# scenario planned and executed, committed) and the full demo video
# (docs/video/demo.webm, about two minutes, not committed).
#
#   docs/video/build.sh            # both
#   docs/video/build.sh gif        # only docs/demo.gif
#   docs/video/build.sh video      # only the demo video
#
# The video is a WebM encoded by ffmpeg when ffmpeg is on PATH (Debian:
# apt-get install ffmpeg); without it the demo is written as
# docs/video/demo.gif instead. Fast Downward is used for the comparison
# part of the demo; without it the window greys out its button and the
# demo shows that instead. Needs xvfb-run (apt-get install xvfb xauth).
set -euo pipefail
cd "$(dirname "$0")/../.."

what="${1:-all}"
cargo build --release --quiet
bin="${CARGO_TARGET_DIR:-target}/release/armplan"
[ -x "$bin" ] || bin="target/release/armplan"
if [ -z "${FAST_DOWNWARD:-}" ] && [ -x planners/install-fast-downward.sh ]; then
  # The installer is idempotent; a failure only greys out Fast Downward.
  FAST_DOWNWARD="$(planners/install-fast-downward.sh 2>/dev/null || true)"
  [ -n "$FAST_DOWNWARD" ] && export FAST_DOWNWARD
fi

film() { # script output [options...]
  local script="$1" out="$2"
  shift 2
  echo "build.sh: filming $script into $out" >&2
  xvfb-run -a -s "-screen 0 1280x800x24" \
    "$bin" gui --size 1280x800 --script "$script" --record "$out" "$@"
}

if [ "$what" = all ] || [ "$what" = gif ]; then
  film docs/video/readme.script docs/demo.gif --record-fps 10
fi
if [ "$what" = all ] || [ "$what" = video ]; then
  if command -v ffmpeg >/dev/null; then
    film docs/video/demo.script docs/video/demo.webm --record-fps 20
  else
    echo "build.sh: ffmpeg not found: writing the demo as a GIF" >&2
    film docs/video/demo.script docs/video/demo.gif --record-scale 2 --record-fps 10
  fi
fi
