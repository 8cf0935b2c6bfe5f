#!/usr/bin/env bash
# The student's loop, timed: from saving a changed solution file to seeing one lab's result, and the whole skeleton
# suite, in a fresh student skeleton, before (an earlier commit, built in a scratch clone) and after (this checkout),
# with where the time goes: Maven's start, enforcer and resources, compile, test-compile, Surefire's fork with the JVM's
# start and JUnit's discovery, GL contexts, the tests themselves, the score, Maven's end.
#
# usage: bench/student-loop.sh [--runs N] [--suite-runs M] [--before COMMIT] [--out FILE]
#   --runs N        one-lab runs per version (default 5): lab 2 (texture-object) solved, one file saved before each run
#   --suite-runs M  whole-suite runs per version (default 3; 0 leaves the suite out)
#   --before COMMIT the version to compare against (default 7c655d8, the commit before issue 16's grading loop)
#   --out FILE      the report, markdown (default target/bench/student-loop.md)
#   --keep DIR      keep every run's Maven log, Surefire reports and results.json in DIR
#
# Before and after run alternately in the same session, so the machine's load falls on both alike; the report gives
# the median of each phase, its spread (min-max), the load average before each run and what else was running. The
# lab's command: after, `mvn test -Dgroups=texture-object`; before, `mvn test -Dtest=TextureObjectLabTest` (before,
# -Dgroups=texture-object ran no test). Both with `-B -ntp`, under one Xvfb server started here (a student with a
# display needs none). Needs git, python3, Xvfb, and the Maven repository already filled (it runs offline-capable).
set -euo pipefail
cd "$(dirname "$0")/.."
project=$(pwd)
runs=5
suite_runs=3
before=7c655d8
out=target/bench/student-loop.md
keep=
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --suite-runs) suite_runs=$2; shift 2 ;;
    --before) before=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    *) echo "student-loop: unknown option $1 (see the usage at the top of $0)" >&2; exit 2 ;;
  esac
done
mkdir -p "$(dirname "$out")"
work=$(mktemp -d /tmp/student-loop.XXXXXX)
xvfb_pid=
cleanup() {
  if [ -n "$xvfb_pid" ]; then kill "$xvfb_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

# One Xvfb for every run (xvfb-run would add its own start to each).
exec 3>"$work/display"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
for _ in $(seq 50); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=":$(head -1 "$work/display")"
# Maven's log with the time of each line: the phases are read from the "--- plugin:goal" lines.
export MAVEN_OPTS="${MAVEN_OPTS:-} -Dorg.slf4j.simpleLogger.showDateTime=true -Dorg.slf4j.simpleLogger.dateTimeFormat=HH:mm:ss.SSS"

lab_file=src/main/java/viscomp/texture/TextureObjectLab.java
echo "student-loop: building the versions (after: this checkout; before: $before in a scratch clone)"
if [ ! -f target/viscomp-labs.jar ] || [ -n "$(find src pom.xml -newer target/viscomp-labs.jar -print -quit)" ]; then
  mvn -q -B -ntp package -DskipTests
fi
git clone -q "$project" "$work/before-project"
git -C "$work/before-project" checkout -q "$before"
(cd "$work/before-project" && mvn -q -B -ntp package -DskipTests)

for version in before after; do
  jar=$project/target/viscomp-labs.jar
  source_project=$project
  if [ "$version" = before ]; then jar=$work/before-project/target/viscomp-labs.jar; source_project=$work/before-project; fi
  java -jar "$jar" skeleton --out "$work/$version" --project "$source_project" >/dev/null
  # Lab 2 done, as a student who wrote steps 1, 2 and 4 has it; two copies that differ by a comment, saved in turn.
  python3 "$project/bench/solve-step.py" "$source_project/$lab_file" "$work/$version/$lab_file" 1 2 4 >/dev/null
  cp "$work/$version/$lab_file" "$work/$version-solved-a.java"
  { cat "$work/$version-solved-a.java"; echo "// saved again"; } >"$work/$version-solved-b.java"
  # The first build compiles everything and fills the caches: not measured.
  (cd "$work/$version" && mvn -B -ntp -q test-compile >/dev/null 2>&1) || true
done

lab_args() { if [ "$1" = before ]; then echo "-Dtest=TextureObjectLabTest"; else echo "-Dgroups=texture-object"; fi; }

# run VERSION KIND N: saves the lab file, runs mvn, keeps its log and Surefire's reports as $work/logs/VERSION-KIND-N.*
mkdir -p "$work/logs"
run() {
  local version=$1 kind=$2 n=$3 args=
  local dir=$work/$version name=$work/logs/$version-$kind-$n
  if [ "$kind" = lab ]; then args=$(lab_args "$version"); fi
  if [ $((n % 2)) -eq 0 ]; then cp "$work/$version-solved-a.java" "$dir/$lab_file"; else cp "$work/$version-solved-b.java" "$dir/$lab_file"; fi
  rm -rf "$dir/target/surefire-reports"
  cut -d' ' -f1 /proc/loadavg >"$name.load"
  local start
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  (cd "$dir" && mvn -B -ntp test $args >"$name.log" 2>&1) || true
  local end
  end=$(date +%s.%N)
  echo "$start $end" >"$name.time"
  mkdir -p "$name.reports"
  cp "$dir"/target/surefire-reports/TEST-*.xml "$name.reports/" 2>/dev/null || true
  cp "$dir/target/grading/results.json" "$name.results.json" 2>/dev/null || true
  printf '  %-6s %-5s run %d: %5.1f s (load %s)\n' "$version" "$kind" "$n" "$(echo "$end - $start" | bc)" "$(cat "$name.load")"
}

others() { ps -eo pcpu,etimes,args --sort=-pcpu | awk 'NR > 1 && $1 > 5' | grep -v "$work" | cut -c1-150 | head -8; }
{ echo "machine: $(nproc) cores, $(free -g | awk '/Mem:/ {print $2}') GiB, $(java -version 2>&1 | head -1), $(mvn -B -v 2>/dev/null | head -1 | cut -c1-40)"
  echo "load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "other processes over 5% CPU at the start:"; others | sed 's/^/    /'; } >"$work/machine"
cat "$work/machine"

echo "student-loop: one lab, $runs runs each (save, then mvn test)"
for n in $(seq "$runs"); do run before lab "$n"; run after lab "$n"; done
if [ "$suite_runs" -gt 0 ]; then
  echo "student-loop: the whole skeleton suite, $suite_runs runs each (save, then mvn test)"
  for n in $(seq "$suite_runs"); do run before suite "$n"; run after suite "$n"; done
fi
{ echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "other processes over 5% CPU at the end:"; others | sed 's/^/    /'; } >>"$work/machine"

python3 "$project/bench/student-loop-report.py" "$work" "$runs" "$suite_runs" "$before" "$(git rev-parse --short HEAD)" >"$out"
cat "$out"
echo "student-loop: wrote $out"
if [ -n "$keep" ]; then mkdir -p "$keep" && cp -r "$work/logs" "$work/machine" "$keep/" && echo "student-loop: the runs' logs are in $keep"; fi
