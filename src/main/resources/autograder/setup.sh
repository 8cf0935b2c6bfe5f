#!/usr/bin/env bash
# Gradescope runs this once, as root, on its Ubuntu 22.04 base image, with the bundle unpacked in /autograder/source
# (docs/instructor/autograder.md). It installs JDK 17 (not -headless: JOGL needs AWT's X11 library), Xvfb and Mesa from Ubuntu's packages and Maven 3.9 with the
# project's Maven Wrapper (Ubuntu 22.04's own Maven is 3.6.3, older than the 3.8.7 the pom requires), creates the
# unprivileged user the students' code runs as, fetches every Maven artifact the grading needs into a repository the
# grading reads offline ($AUTOGRADER_ROOT/m2), builds the grader's own jar and the catalog of graded tests from the
# pristine project, and proves the whole thing by grading the untouched skeleton offline (it must score 0, every graded
# test reported). Needs the network (apt, Maven Central); run_autograder does not (mvn -o).
# Rehearsal (CI): AUTOGRADER_ROOT=/some/folder AUTOGRADER_SKIP_APT=1 AUTOGRADER_M2_SEED=~/.m2/repository bash setup.sh
set -euo pipefail
ROOT=${AUTOGRADER_ROOT:-/autograder}
SOURCE=$ROOT/source
M2=${AUTOGRADER_M2:-$ROOT/m2}
USER_NAME=${AUTOGRADER_USER:-viscomp-student}
start=$(date +%s)
log() { echo "setup: $* ($(( $(date +%s) - start )) s)"; }

if [ "${AUTOGRADER_SKIP_APT:-0}" != 1 ]; then
  log "apt: JDK 17, Maven, Xvfb, Mesa"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends openjdk-17-jdk xvfb xauth libgl1-mesa-dri libglx-mesa0 \
    libgl1 libegl1 libgles2 libxrender1 libxtst6 libxi6 libxxf86vm1 ca-certificates curl unzip procps util-linux
fi
java -version 2>&1 | sed -n 1p

if ! id "$USER_NAME" >/dev/null 2>&1; then
  log "the unprivileged user $USER_NAME"
  useradd --system --create-home --shell /usr/sbin/nologin "$USER_NAME"
fi

# The bundle is root's: the student's user may not read the hidden tests in it.
chown -R root:root "$SOURCE"
chmod 700 "$SOURCE"
chmod 755 "$SOURCE"/run_autograder "$SOURCE"/student-java "$SOURCE"/setup.sh
[ "$SOURCE" = /autograder/source ] && [ -d /autograder ] && cp "$SOURCE"/run_autograder /autograder/run_autograder

# The Maven repository: readable by the student's user (its test JVM loads the jars from it), writable by root only.
mkdir -p "$M2"
if [ -n "${AUTOGRADER_M2_SEED:-}" ]; then
  log "seeding $M2 from $AUTOGRADER_M2_SEED (hard links)"
  cp -al "$AUTOGRADER_M2_SEED"/. "$M2"/ 2>/dev/null || cp -a "$AUTOGRADER_M2_SEED"/. "$M2"/
fi
# Maven: AUTOGRADER_MVN (a rehearsal on a machine with Maven 3.8.7 or newer), else the project's wrapper's Maven,
# downloaded once into $ROOT/maven-home; run_autograder reads its path from source/maven-command.
if [ -n "${AUTOGRADER_MVN:-}" ]; then
  mvn_command=$AUTOGRADER_MVN
else
  log "Maven: the wrapper's Maven into $ROOT/maven-home"
  MAVEN_USER_HOME=$ROOT/maven-home bash "$SOURCE/project/mvnw" -q -v >/dev/null
  mvn_command=$(find "$ROOT/maven-home/wrapper/dists" -path '*/bin/mvn' -type f | sort | tail -1)
  chmod -R a+rX "$ROOT/maven-home"
fi
[ -n "$mvn_command" ] || { echo "setup: FAILED: no Maven" >&2; exit 1; }
echo "$mvn_command" > "$SOURCE/maven-command"
"$mvn_command" -v 2>&1 | sed -n 1p
MVN=("$mvn_command" -B -ntp -Dmaven.repo.local="$M2")

build=$(mktemp -d "$ROOT/setup-build.XXXXXX")
trap 'rm -rf "$build"' EXIT
cp -a "$SOURCE/project" "$build/project"
cd "$build/project"
log "Maven: dependencies and plugins (online)"
"${MVN[@]}" -q dependency:go-offline
# go-offline misses what plugins resolve when they run (Surefire's JUnit Platform provider, exec's and shade's own
# dependencies): run each goal the grading uses once, online, so that they are fetched too.
"${MVN[@]}" -q package -DskipTests
"${MVN[@]}" -q surefire:test -Dtest=KebabCaseTest
"${MVN[@]}" -q exec:java -Dexec.classpathScope=test -Dexec.mainClass=viscomp.grading.junit.CatalogExport -Dexec.args="$SOURCE/catalog.json"
cp target/viscomp-labs.jar "$SOURCE/grader.jar"
chmod -R a+rX "$M2"
find "$M2" -type d -exec chmod 755 {} +
cd /

# The proof: the untouched skeleton graded exactly as a submission is, offline (AUTOGRADER_SETUP_PROOF=0 skips it: a
# developer's rehearsal of one case only; never on Gradescope).
if [ "${AUTOGRADER_SETUP_PROOF:-1}" = 0 ]; then log "done (no proof)"; exit 0; fi
log "the proof: grading the untouched skeleton offline"
proof=$(mktemp -d "$ROOT/setup-proof.XXXXXX")
mkdir -p "$proof/submission" "$proof/results"
AUTOGRADER_ROOT=$ROOT AUTOGRADER_SUBMISSION=$proof/submission AUTOGRADER_RESULTS=$proof/results \
  bash "$SOURCE/run_autograder" > "$proof/log" 2>&1 || { tail -60 "$proof/log"; echo "setup: FAILED: the proof run broke" >&2; exit 1; }
java -cp "$SOURCE/grader.jar" viscomp.grading.Autograder check --results "$proof/results/results.json" --catalog "$SOURCE/catalog.json" \
  --expect-full none || { tail -60 "$proof/log"; exit 1; }
rm -rf "$proof"
log "done"
