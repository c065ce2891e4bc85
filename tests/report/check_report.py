#!/usr/bin/python3
"""Checks scripts/report end to end against a real gamecam (one CTest test per case).

    check_report.py --report PATH --gamecam PATH --source DIR --work DIR CASE
"""

import argparse
import json
import os
import shutil
import subprocess
import sys

SITUATIONS = ["a_ledge", "h_same_height"]
STRATEGIES = ["none", "ray"]


def fail(msg):
    print(f"FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


def run_report(args, *extra):
    cmd = [sys.executable, args.report, *extra]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=280)
    print("$ " + " ".join(cmd))
    print(proc.stdout, end="")
    print(proc.stderr, end="", file=sys.stderr)
    return proc


def table(md_path):
    """The metrics table of report.md: header cells and the rows, as lists of cells."""
    lines = open(md_path).read().splitlines()
    start = next((i for i, l in enumerate(lines) if l.startswith("| situation | strategy |")),
                 None)
    if start is None:
        fail(f"{md_path}: no table starting with '| situation | strategy |'")
    header = [c.strip() for c in lines[start].strip("|").split("|")]
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        rows.append([c.strip().strip("*") for c in line.strip().strip("|").split("|")])
    return header, rows


def writes_the_table_and_plots(args):
    out = os.path.join(args.work, "two-by-two")
    shutil.rmtree(out, ignore_errors=True)
    scripts = [os.path.join(args.source, "scripts", "situations", s + ".yaml")
               for s in SITUATIONS]
    proc = run_report(args, "--gamecam", args.gamecam, "--strategies", ",".join(STRATEGIES),
                      "--scripts", *scripts, "--out", out, "-q")
    if proc.returncode != 0:
        fail(f"scripts/report exited {proc.returncode}")
    for name in ["report.md", "report.html"] + [s + ".png" for s in SITUATIONS]:
        path = os.path.join(out, name)
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            fail(f"{path} missing or empty")
    for s in SITUATIONS:
        with open(os.path.join(out, s + ".png"), "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                fail(f"{s}.png is not a PNG")

    header, rows = table(os.path.join(out, "report.md"))
    want = [(s, k) for s in SITUATIONS for k in STRATEGIES]
    got = [(r[0], r[1]) for r in rows]
    if got != want:
        fail(f"table rows {got}, expected {want}")
    col = {h: i for i, h in enumerate(header)}
    for needed in ("occluded fraction", "longest occluded (s)", "penetrating frames (> 1 cm)",
                   "max penetration (m)", "stuck (s)", "reversals/s", "max jerk (m/s³)",
                   "goal"):
        if needed not in col:
            fail(f"table has no column '{needed}' (columns: {header})")
    for row in rows:
        name, strat = row[0], row[1]
        with open(os.path.join(out, "runs", name, strat, "summary.json")) as f:
            s = json.load(f)
        if s["avoidance"] != strat:
            fail(f"{name}/{strat}: summary.json says avoidance {s['avoidance']}")
        checks = [("longest occluded (s)", f"{s['longest_occluded_s']:.2f}"),
                  ("penetrating frames (> 1 cm)", str(s["penetrating_frames"])),
                  ("max penetration (m)", f"{s['max_penetration_m']:.3f}"),
                  ("stuck (s)", f"{s['stuck_time_s']:.2f}"),
                  ("reversals/s", f"{s['distance_reversals_per_s']:.2f}")]
        for column, expected in checks:
            if row[col[column]] != expected:
                fail(f"{name}/{strat}: '{column}' is {row[col[column]]}, summary.json gives "
                     f"{expected}")
        meets = (s["longest_occluded_s"] <= 0.25 + 1e-9 and s["penetrating_frames"] == 0
                 and s["stuck_time_s"] <= 1e-9 and s["distance_reversals_per_s"] <= 1 + 1e-9)
        goal = row[col["goal"]]
        if (goal == "pass") != meets:
            fail(f"{name}/{strat}: goal cell '{goal}' but the summary "
                 f"{'meets' if meets else 'misses'} the goal")
    # The ledge without avoidance is occluded for seconds: the goal must fail there.
    ledge_none = rows[0]
    if not ledge_none[col["goal"]].startswith("fail"):
        fail("a_ledge / none passes the goal; it is occluded for seconds")

    html = open(os.path.join(out, "report.html")).read()
    for s in SITUATIONS:
        if f"src='{s}.png'" not in html:
            fail(f"report.html does not show {s}.png")
    md = open(os.path.join(out, "report.md")).read()
    if "## The thesis's claims, measured" not in md:
        fail("report.md has no claims section")
    for verdict in ("agrees", "disagrees", "partly", "not measured"):
        if f"— **{verdict}**" in md:
            break
    else:
        fail("report.md's claims carry no verdict")
    print("ok")


def expect_exit_two(args, extra, words):
    proc = run_report(args, *extra)
    if proc.returncode != 2:
        fail(f"exit {proc.returncode}, expected 2")
    for w in words:
        if w not in proc.stderr:
            fail(f"the message does not name '{w}': {proc.stderr!r}")
    print("ok")


def main():
    ap = argparse.ArgumentParser()
    for a in ("--report", "--gamecam", "--source", "--work"):
        ap.add_argument(a, required=True)
    ap.add_argument("case")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    one = [os.path.join(args.source, "scripts", "situations", "h_same_height.yaml")]
    out = os.path.join(args.work, "out-" + args.case)
    if args.case == "WritesTheTableAndPlotsForTwoSituationsAndTwoStrategies":
        writes_the_table_and_plots(args)
    elif args.case == "ExitsTwoWhenGamecamIsMissing":
        missing = os.path.join(args.work, "no-such-gamecam")
        expect_exit_two(args, ["--gamecam", missing, "--scripts", *one, "--out", out],
                        ["no-such-gamecam", "--gamecam"])
    elif args.case == "ExitsTwoForAnUnknownStrategy":
        expect_exit_two(args, ["--gamecam", args.gamecam, "--strategies", "ray,bogus",
                               "--scripts", *one, "--out", out], ["bogus"])
    elif args.case == "ExitsTwoWhenARunFails":
        bad = os.path.join(args.work, "broken_script.yaml")
        with open(bad, "w") as f:
            f.write("level: no_such_level.obj\nduration: 1.0\n")
        expect_exit_two(args, ["--gamecam", args.gamecam, "--strategies", "ray",
                               "--scripts", bad, "--out", out], ["broken_script", "failed"])
    else:
        fail(f"unknown case {args.case}")


if __name__ == "__main__":
    main()
