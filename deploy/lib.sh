# Shared by run-demo and run-tests: configure and build one preset, and find an X display.
# Source it; REPO is the checkout.
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
JOBS=${JOBS:-$(nproc)}

build_preset() { # preset [targets...]
  local preset=$1; shift
  cmake --preset "$preset" -S "$REPO" >/dev/null
  if [ $# -gt 0 ]; then
    cmake --build "$REPO/build/$preset" -j"$JOBS" --target "$@"
  else
    cmake --build "$REPO/build/$preset" -j"$JOBS"
  fi
}

# Starts Xvfb on a free display when there is none; sets DISPLAY and XVFB_PID.
ensure_display() {
  XVFB_PID=
  if [ -n "${DISPLAY:-}" ]; then return 0; fi
  local n
  for n in $(seq 90 120); do
    [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ] || break
  done
  Xvfb ":$n" -screen 0 1920x1080x24 -nolisten tcp >/dev/null 2>&1 &
  XVFB_PID=$!
  export DISPLAY=":$n"
  for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$n" ] && return 0; sleep 0.1; done
  echo "could not start Xvfb on :$n" >&2
  return 1
}
