#!/usr/bin/env python3
"""CI: checks target/grading/report.html as a real browser shows it, against the run's results.json.

usage: check-report.py GRADING_DIR DOM_FILE SCREENSHOT [LAB POINTS TEST]

DOM_FILE is Chromium's --dump-dom of the report, SCREENSHOT its --screenshot. Checks: the page's heading and points table
give every lab of results.json with its points ("4 of 6 points"); every graded test of the run is on the page with its
outcome; every picture the page shows is a file that exists; a failed image test shows its expected, actual and diff
pictures; the screenshot is a picture with something in it. With LAB POINTS TEST: that lab must show POINTS points and
TEST (Class.method) must be on the page as failed with its three pictures.
"""
import html.parser
import json
import os
import subprocess
import sys


class Page(html.parser.HTMLParser):
    """The text of the points table's rows, the page's images and each test block's text."""

    def __init__(self):
        super().__init__()
        self.rows, self.images, self.tests, self.h1 = [], [], [], ""
        self._row = None
        self._in_points = self._in_h1 = False
        self._test_depth = 0
        self._depth = 0

    VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag not in self.VOID:
            self._depth += 1
        if tag == "table" and "points" in a.get("class", ""):
            self._in_points = True
        if self._in_points and tag == "tr":
            self._row = []
        if tag == "h1":
            self._in_h1 = True
        if tag == "img":
            self.images.append((a.get("src", ""), a.get("alt", "")))
            if self._test_depth:
                self.tests[-1]["images"].append(a.get("alt", ""))
        if tag == "div" and a.get("class", "").startswith("test ") and not self._test_depth:
            self.tests.append({"class": a["class"], "text": "", "images": []})
            self._test_depth = self._depth

    def handle_endtag(self, tag):
        if tag == "table":
            self._in_points = False
        if tag == "tr" and self._row is not None:
            self.rows.append(" ".join(" ".join(self._row).split()))
            self._row = None
        if tag == "h1":
            self._in_h1 = False
        if self._test_depth == self._depth:
            self._test_depth = 0
        self._depth -= 1

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in self.VOID:
            self._depth -= 1

    def handle_data(self, data):
        if self._row is not None:
            self._row.append(data)
        if self._in_h1:
            self.h1 += data
        if self._test_depth:
            self.tests[-1]["text"] += data


def points(x):
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


def main():
    grading, dom_file, shot = sys.argv[1:4]
    want = sys.argv[4:7] if len(sys.argv) >= 7 else None
    problems = []
    results = json.load(open(os.path.join(grading, "results.json")))
    page = Page()
    page.feed(open(dom_file, encoding="utf-8").read())
    labs = results["extra_data"]["labs"]
    earned = sum(l["score"] for l in labs.values())
    of = sum(max(l["lab_points"], l["max_score"]) for l in labs.values())
    total = f"{points(earned)} of {points(of)} points"
    if total not in page.h1:
        problems.append(f"the heading says '{page.h1.strip()}', results.json {total}")
    for lab, l in labs.items():
        line = f"{lab} {points(l['score'])} of {points(max(l['lab_points'], l['max_score']))} points"
        if not any(r.startswith(line) for r in page.rows):
            problems.append(f"the points table has no row '{line} ...' (rows: {page.rows})")
    if not any(r.startswith("total " + total) for r in page.rows):
        problems.append(f"the points table has no 'total {total}' row (rows: {page.rows})")
    for t in results["tests"]:
        name = t["name"].split(": ", 1)[1]
        blocks = [b for b in page.tests if name in b["text"]]
        if not blocks:
            problems.append(f"the graded test {name} is not on the page")
            continue
        outcome = t.get("extra_data", {}).get("outcome", "")
        if t["status"] == "passed" and "passed" not in blocks[0]["class"]:
            problems.append(f"{name} passed but its block is '{blocks[0]['class']}'")
        if t["status"] != "passed" and "passed" in blocks[0]["class"].split():
            problems.append(f"{name} did not pass ({outcome}) but its block is '{blocks[0]['class']}'")
        if t.get("extra_data", {}).get("images") and len(blocks[0]["images"]) < 3:
            problems.append(f"{name} wrote {t['extra_data']['images']} but its block shows {blocks[0]['images']}")
    for src, alt in page.images:
        path = os.path.normpath(os.path.join(grading, src))
        if not os.path.isfile(path):
            problems.append(f"the picture '{alt}' ({src}) is no file: {path}")
    if want:
        lab, expected_points, test = want
        row = next((r for r in page.rows if r.startswith(lab + " ")), "")
        if not row.startswith(f"{lab} {expected_points} of"):
            problems.append(f"{lab}'s row is '{row}', expected {expected_points} points")
        block = next((b for b in page.tests if test in b["text"]), None)
        if block is None or "failed" not in block["class"].split() or len(block["images"]) < 3:
            problems.append(f"{test} should be on the page as failed with expected, actual and diff: {block}")
    colours = subprocess.run(["identify", "-format", "%k %w %h", shot], capture_output=True, text=True)
    if colours.returncode != 0:
        problems.append(f"the screenshot {shot} is no picture: {colours.stderr.strip()}")
    else:
        k, w, h = (int(x) for x in colours.stdout.split())
        if k < 50:
            problems.append(f"the screenshot {shot} ({w}x{h}) has only {k} colours: a blank page?")
    if problems:
        print("ci: FAILED: the grading report in Chromium:", file=sys.stderr)
        for p in problems:
            print("  " + p, file=sys.stderr)
        sys.exit(1)
    print(f"ci: the grading report in Chromium: {total}, {len(page.rows)} rows in its points table, {len(page.tests)} graded"
          f" tests, {len(page.images)} pictures, all there (screenshot {shot})")


main()
