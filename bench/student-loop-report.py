#!/usr/bin/env python3
"""The report of bench/student-loop.sh from its runs' logs: a markdown table of each phase's median (min-max), before and after.

usage: student-loop-report.py WORK RUNS SUITE_RUNS BEFORE AFTER   (WORK holds machine and logs/, as the script or its --keep leaves them)
"""
import glob, json, os, re, statistics, sys
import xml.etree.ElementTree as ET

work, runs, suite_runs, before, after = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
STAMP = re.compile(r"^(\d\d):(\d\d):(\d\d)\.(\d\d\d) \[\w+\] (.*)$")
PHASES = ["Maven start", "enforcer, resources", "compile", "test resources, test-compile", "Surefire outside the test classes",
          "· Surefire's setup, the fork's launch", "· the test JVM's start, JUnit's discovery", "· the catalog of graded tests",
          "· the test JVM's end, Surefire's reports", "GL contexts", "tests", "score (ConsoleScore)", "Maven end", "total"]


def seconds(h, m, s, ms):
    return int(h) * 3600 + int(m) * 60 + int(s) + int(ms) / 1000


def phases(name):
    start, end = (float(x) for x in open(name + ".time").read().split())
    day = start - (start % 86400)
    marks = {}
    for line in open(name + ".log", errors="replace"):
        m = STAMP.match(re.sub(r"\x1b\[[0-9;]*m", "", line).strip())
        if not m:
            continue
        t = day + seconds(*m.groups()[:4])
        if t < start - 43200: t += 86400
        text = m.group(5)
        for key, pattern in [("first", r"^--- maven-enforcer-plugin"), ("first", r"^--- maven-resources-plugin:[^:]+:resources "),
                             ("compile", r"^--- maven-compiler-plugin:[^:]+:compile "),
                             ("testResources", r"^--- maven-resources-plugin:[^:]+:testResources "),
                             ("surefire", r"^--- maven-surefire-plugin"), ("score", r"^--- exec-maven-plugin"),
                             ("build", r"^BUILD (SUCCESS|FAILURE)")]:
            if re.search(pattern, text) and key not in marks:
                marks[key] = t
    if "build" not in marks or "surefire" not in marks:
        raise SystemExit(f"student-loop: {name}.log has no Surefire or BUILD line: see the log")
    after_surefire = marks.get("score", marks["build"])
    gl = tests = 0.0
    for report in glob.glob(name + ".reports/TEST-*.xml"):
        suite = ET.parse(report).getroot()
        cases = suite.findall("testcase")
        case_time = sum(float(c.get("time", 0)) for c in cases)
        tests += case_time
        if any("GlThread" in c.get("name", "") for c in cases):
            gl += max(0.0, float(suite.get("time", 0)) - case_time)
        else:
            tests += max(0.0, float(suite.get("time", 0)) - case_time)
    surefire = after_surefire - marks["surefire"]
    p = {
        "Maven start": marks["first"] - start,
        "enforcer, resources": marks["compile"] - marks["first"],
        "compile": marks["testResources"] - marks["compile"],
        "test resources, test-compile": marks["surefire"] - marks["testResources"],
        "Surefire outside the test classes": max(0.0, surefire - gl - tests),
        "GL contexts": gl,
        "tests": tests,
        "score (ConsoleScore)": marks["build"] - marks["score"] if "score" in marks else 0.0,
        "· Surefire's setup, the fork's launch": None, "· the test JVM's start, JUnit's discovery": None,
        "· the catalog of graded tests": None, "· the test JVM's end, Surefire's reports": None,
        "Maven end": end - marks["build"],
        "total": end - start,
    }
    # The listener's clock (results.json's extra_data.clock, after only) splits Surefire's share.
    try:
        clock = json.load(open(name + ".results.json"))["extra_data"]["clock"]
        jvm, found, read, written = (clock[k] / 1000 for k in ("jvm_started_ms", "discovered_ms", "catalog_read_ms", "written_ms"))
        p["· Surefire's setup, the fork's launch"] = jvm - marks["surefire"]
        p["· the test JVM's start, JUnit's discovery"] = found - jvm
        p["· the catalog of graded tests"] = read - found
        p["· the test JVM's end, Surefire's reports"] = after_surefire - written
    except (OSError, KeyError, ValueError):
        pass
    p["load"] = float(open(name + ".load").read())
    return p


def summary(version, kind, n):
    rows = [phases(f"{work}/logs/{version}-{kind}-{i}") for i in range(1, n + 1)]
    out = {}
    for k in rows[0]:
        values = [r[k] for r in rows if r[k] is not None]
        out[k] = (statistics.median(values), min(values), max(values)) if values else None
    return out


print("# The student's loop: save a solution file, see the result\n")
print("Made by `bench/student-loop.sh` (" + f"{runs} one-lab runs, {suite_runs} whole-suite runs per version" + "), in fresh"
      " student skeletons under one Xvfb; before and after alternate run by run. Lab 2 (texture-object) is solved (steps 1,"
      " 2 and 4 written) and TextureObjectLab.java is saved again before every run, so every run recompiles one file."
      f" Before: {before} (`mvn -B -ntp test -Dtest=TextureObjectLabTest`); after: {after} (`mvn -B -ntp test"
      " -Dgroups=texture-object`); the suite: `mvn -B -ntp test`. Seconds, median (min-max); 'Surefire outside the test"
      " classes' is Surefire's time less its test classes' time (its parts, marked ·, from the grading listener's clock in"
      " results.json: after only); 'GL contexts' is the GL test classes' time outside"
      " their test methods (the context made and destroyed per class).\n")
print("```")
print(open(f"{work}/machine").read().rstrip())
print("```\n")
kinds = [("lab", runs, "one lab (texture-object), save to score")] + ([("suite", suite_runs, "the whole skeleton suite")] if suite_runs else [])
for kind, n, title in kinds:
    b, a = summary("before", kind, n), summary("after", kind, n)
    print(f"## {title}\n")
    print("| phase | before | after |")
    print("|---|---|---|")
    for k in PHASES + ["load"]:
        fmt = lambda s: "-" if s is None else f"{s[0]:.1f} ({s[1]:.1f}-{s[2]:.1f})"
        label = "**total**" if k == "total" else ("load average before the run" if k == "load" else k)
        print(f"| {label} | {fmt(b[k])} | {fmt(a[k])} |")
    print(f"\nafter / before, total: {a['total'][0] / b['total'][0]:.2f}\n")
