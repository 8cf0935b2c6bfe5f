#!/usr/bin/env python3
"""Writes one lab step's solution into a student skeleton's file, as a student who finished that step would.

usage: solve-step.py PROJECT_FILE SKELETON_FILE STEP...   (e.g. src/main/java/viscomp/texture/TextureObjectLab.java 1 2)

The project file's solution regions (// BEGIN SOLUTION ... // END SOLUTION, with its "// STUB: ..." line) are matched to
the skeleton's stub lines by the stub's text; the regions whose stub says "step K" for a given K are written in.
Java regions only (GLSL regions have the same markers and work the same way).
"""
import re
import sys


def regions(lines):
    """(stub line text, solution body lines) for every solution region of the project file."""
    out, i = [], 0
    while i < len(lines):
        if lines[i].strip() == "// BEGIN SOLUTION":
            j = i + 1
            stub = None
            body = []
            while lines[j].strip() != "// END SOLUTION":
                s = lines[j].strip()
                if s.startswith("// STUB:") and stub is None:
                    stub = s[len("// STUB:"):].strip()
                else:
                    body.append(lines[j])
                j += 1
            out.append((stub, body))
            i = j
        i += 1
    return out


def main():
    project, skeleton, steps = sys.argv[1], sys.argv[2], {int(s) for s in sys.argv[3:]}
    regs = regions(open(project).read().splitlines(keepends=True))
    text = open(skeleton).read().splitlines(keepends=True)
    done = 0
    for stub, body in regs:
        m = re.search(r"\)\s+steps?\s+(\d+)", stub or "")
        if not m or int(m.group(1)) not in steps:
            continue
        for k, line in enumerate(text):
            if line.strip() == stub:
                text[k:k + 1] = body
                done += 1
                break
        else:
            sys.exit(f"solve-step: {skeleton}: no stub line '{stub[:60]}...' (already solved?)")
    if done == 0:
        sys.exit(f"solve-step: {project}: no solution region for steps {sorted(steps)}")
    open(skeleton, "w").write("".join(text))
    print(f"solve-step: {skeleton}: {done} region(s) of steps {sorted(steps)} written")


main()
