#!/usr/bin/env bash
# Esc to exit in a demo's slowest mode, as an instructor meets it: a real window under Xvfb, Esc typed with
# xdotool, the time from the key to the end of the java process. Prints each run, the median and the range.
# Usage (from the project folder, after `mvn -q package -DskipTests`):
#   bash docs/lecture-hall/esc-to-exit.sh [RUNS] [extra demo options, e.g. --budget 0]
# Without a budget (--budget 0) every frame of anisotropic-16x is drawn at 1280x720 (seconds on llvmpipe),
# so Esc lands in the middle of a frame.
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-5}
shift || true
jar=target/viscomp-labs.jar
[ -f "$jar" ] || { echo "no $jar: run mvn -q package -DskipTests first" >&2; exit 2; }
number_file=$(mktemp)
log=$(mktemp)
Xvfb -displayfd 3 -screen 0 1280x1024x24 3>"$number_file" >/dev/null 2>&1 & # a free display, its number written to fd 3
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -f "$number_file" "$log"' EXIT
for _ in $(seq 1 200); do grep -q '^[0-9][0-9]*$' "$number_file" 2>/dev/null && break; sleep 0.1; done
grep -q '^[0-9][0-9]*$' "$number_file" || { echo "Xvfb did not start" >&2; exit 1; }
export DISPLAY=":$(cat "$number_file")"
times=()
window_times=()
for i in $(seq 1 "$runs"); do
  java -jar "$jar" demo mipmap-filters --mode anisotropic-16x --size 1280x720 "$@" >"$log" 2>&1 &
  demo=$!
  window=""
  for _ in $(seq 1 300); do
    window=$(xdotool search --name "mipmap-filters" 2>/dev/null | head -1 || true)
    [ -n "$window" ] && break
    sleep 0.2
  done
  [ -n "$window" ] || { echo "run $i: no window; the demo said:" >&2; cat "$log" >&2; kill "$demo" 2>/dev/null; exit 1; }
  sleep 8 # the demo runs a while: frames drawing, sizes settled
  start=$(date +%s%N)
  xdotool key --window "$window" Escape 2>/dev/null
  gone=""
  # ended: gone, or a zombie (its exit status not yet collected by this shell)
  while kill -0 "$demo" 2>/dev/null && [ "$(awk '{print $3}' "/proc/$demo/stat" 2>/dev/null)" != Z ]; do
    if [ -z "$gone" ] && ! xwininfo -id "$window" >/dev/null 2>&1; then gone=$(date +%s%N); fi
    sleep 0.01
  done
  end=$(date +%s%N)
  [ -n "$gone" ] || gone=$end
  ms=$(( (end - start) / 1000000 ))
  window_ms=$(( (gone - start) / 1000000 ))
  window_times+=("$window_ms")
  wait "$demo" || true
  times+=("$ms")
  echo "run $i: Esc to the window gone $window_ms ms, to the process ended $ms ms"
done
sorted=($(printf '%s\n' "${window_times[@]}" | sort -n))
echo "window gone: median $(( sorted[${#sorted[@]} / 2] )) ms, range ${sorted[0]}-${sorted[-1]} ms"
sorted=($(printf '%s\n' "${times[@]}" | sort -n))
echo "process ended: median $(( sorted[${#sorted[@]} / 2] )) ms, range ${sorted[0]}-${sorted[-1]} ms over $runs runs ($(nproc) cores, $(uptime | sed 's/.*load average: //') load)"
