#!/usr/bin/python3
"""Checks scripts/report end to end against a real gamecam (one CTest test per case).

    check_report.py --report PATH --gamecam PATH --source DIR --work DIR CASE
"""

import argparse
import csv
import html as htmllib
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import urllib.parse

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


def markdown_table(md_path, starts, what, raw=False):
    """The table of `md_path` whose header line starts with `starts`: header cells and the rows,
    as lists of cells (bold markers stripped unless `raw`); `what` names it when missing."""
    lines = open(md_path).read().splitlines()
    start = next((i for i, l in enumerate(lines) if l.startswith(starts)), None)
    if start is None:
        fail(f"{md_path}: no {what} starting with '{starts}'")
    header = [c.strip() for c in lines[start].strip("|").split("|")]
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() if raw else c.strip().strip("*")
                     for c in line.strip().strip("|").split("|")])
    return header, rows


def table(md_path, raw=False):
    """The metrics table of report.md."""
    return markdown_table(md_path, "| situation | strategy |", "table", raw)


def png_size(path):
    """(width, height) of a PNG file, or fail when it is not one."""
    with open(path, "rb") as f:
        head = f.read(33)
    if len(head) < 33 or head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        fail(f"{path} is not a PNG")
    return struct.unpack(">II", head[16:24])


def bad_stretches(telemetry_path):
    """Runs of consecutive judged frames with bad_shot 1, as [(first row, last row)], and the
    rows: computed here independently of scripts/contact_sheets.py."""
    with open(telemetry_path, newline="") as f:
        rows = list(csv.DictReader(f))
    out, start = [], None
    for i, r in enumerate(rows + [None]):
        bad = r is not None and r["mode"] != "first_person" and r["bad_shot"] == "1"
        if bad and start is None:
            start = i
        elif not bad and start is not None:
            out.append((start, i - 1))
            start = None
    return out, rows


def check_shot_columns(out, header, rows, raw_rows):
    col = {h: i for i, h in enumerate(header)}
    for needed in ("bad-shot fraction", "longest bad shot (s)", "cuts",
                   "max acceleration outside FP (m/s²)", "mean seen fraction", "shot goal"):
        if needed not in col:
            fail(f"table has no column '{needed}' (columns: {header})")
    for row, raw in zip(rows, raw_rows):
        name, strat = row[0], row[1]
        with open(os.path.join(out, "runs", name, strat, "summary.json")) as f:
            s = json.load(f)
        checks = [("bad-shot fraction", f"{s['bad_shot_fraction']:.3f}"),
                  ("longest bad shot (s)", f"{s['longest_bad_shot_s']:.2f}"),
                  ("cuts", str(s["cuts"])),
                  ("max acceleration outside FP (m/s²)",
                   f"{s['max_judged_acceleration_m_s2']:.0f}"),
                  ("mean seen fraction", f"{s['mean_seen_fraction']:.3f}")]
        for column, expected in checks:
            if row[col[column]] != expected:
                fail(f"{name}/{strat}: '{column}' is {row[col[column]]}, summary.json gives "
                     f"{expected}")
        misses = {"bad-shot fraction": s["bad_shot_fraction"] > 0.01 + 1e-9,
                  "longest bad shot (s)": s["longest_bad_shot_s"] > 0.25 + 1e-9,
                  "cuts": s["cuts"] > 0}
        for column, missed in misses.items():
            bold = raw[col[column]].startswith("**")
            if bold != missed:
                fail(f"{name}/{strat}: '{column}' {raw[col[column]]} is "
                     f"{'' if bold else 'not '}bold but {'misses' if missed else 'meets'} "
                     "the shot goal")
        meets = (not any(misses.values()) and s["penetrating_frames"] == 0
                 and s["stuck_time_s"] <= 1e-9)
        shot = row[col["shot goal"]]
        if (shot == "pass") != meets:
            fail(f"{name}/{strat}: shot goal cell '{shot}' but the summary "
                 f"{'meets' if meets else 'misses'} the shot goal")


def check_contact_sheets(out, pairs):
    """Every sheet of report.html: one picture per distinct bad stretch (at most 6), each a
    bad frame of the run, a valid PNG of the size the page states, beside the same moment
    under smart; "no bad shots" where there are none."""
    page = open(os.path.join(out, "report.html")).read()
    for name, strat in pairs:
        m = re.search(rf"<h4 id='sheet-{re.escape(name)}-{re.escape(htmllib.escape(strat))}'>"
                      r"(.*?)(?=<h4|<h3|</body>)", page, re.S)
        if not m:
            fail(f"report.html has no contact sheet for {name} / {strat}")
        sheet = m.group(1)
        stretches, rows = bad_stretches(os.path.join(out, "runs", name, strat,
                                                     "telemetry.csv"))
        imgs = re.findall(r"<img src='([^']+)' width='(\d+)' height='(\d+)' alt='([^']*)'>",
                          sheet)
        if not stretches:
            if "No bad shots" not in sheet or imgs:
                fail(f"{name} / {strat} has no bad shot; its sheet should say so and show none")
            continue
        per_shot = 1 if strat == "smart" else 2
        if len(imgs) != per_shot * min(6, len(stretches)):
            fail(f"{name} / {strat}: {len(imgs)} pictures for {len(stretches)} bad stretches")
        bad_times = {f"{float(r['time']):.3f}" for a, b in stretches for r in rows[a:b + 1]}
        for src, w, h, alt in imgs:
            path = os.path.join(out, urllib.parse.unquote(src))
            if not os.path.isfile(path):
                fail(f"{name} / {strat}: contact-sheet picture {src} is missing")
            if png_size(path) != (int(w), int(h)):
                fail(f"{src} is {png_size(path)}, the page says {w}x{h}")
            if (int(w), int(h)) != (320, 180):
                fail(f"{src}: {w}x{h}, expected 320x180 for a 16:9 script")
            t = re.search(r"at (\d+\.\d{3}) s", alt).group(1)
            if t not in bad_times:
                fail(f"{name} / {strat}: {src} shows {t} s, not a frame of a bad stretch")
            under = src.split("/")[2]
            if under not in (strat, "smart"):
                fail(f"{src}: neither {strat} nor the default strategy")
        companions = [src for src, _, _, _ in imgs if src.split("/")[2] == "smart"]
        if strat != "smart" and len(companions) != len(imgs) // 2:
            fail(f"{name} / {strat}: not every picture has its moment under smart beside it")


def writes_the_table_and_plots(args):
    out = os.path.join(args.work, "two-by-two")
    shutil.rmtree(out, ignore_errors=True)
    scripts = [os.path.join(args.source, "scripts", "situations", s + ".yaml")
               for s in SITUATIONS]
    proc = run_report(args, "--gamecam", args.gamecam, "--strategies", ",".join(STRATEGIES),
                      "--scripts", *scripts, "--out", out, "--no-random", "-q")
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

    check_shot_columns(out, header, rows, table(os.path.join(out, "report.md"), raw=True)[1])
    check_contact_sheets(out, want)

    html = open(os.path.join(out, "report.html")).read()
    for s in SITUATIONS:
        if f"src='{s}.png'" not in html:
            fail(f"report.html does not show {s}.png")
    md = open(os.path.join(out, "report.md")).read()
    if "## Random play\n\nNot run (--no-random)." not in md:
        fail("report.md does not say that --no-random skipped the random-play sets")
    if os.path.exists(os.path.join(out, "random")):
        fail("--no-random: the random-play sets were run anyway")
    if "## The thesis's claims, measured" not in md:
        fail("report.md has no claims section")
    for verdict in ("agrees", "disagrees", "partly", "not measured"):
        if f"— **{verdict}**" in md:
            break
    else:
        fail("report.md's claims carry no verdict")
    print("ok")


# The random-play section (issue 13): a small CI set (2 levels and the tour, 0.2 min) and a
# small validation set (2 levels), checked against the random_summary.json they came from.
RANDOM_STRATEGIES = ["smart", "ray"]
RANDOM_GROUPS = [("CI set, generated levels", "ci", False), ("CI set, tour level", "ci", True),
                 ("validation set, generated levels", "validation", False)]


def random_table(md_path, raw=False):
    """The random-play table of report.md."""
    return markdown_table(md_path, "| set | strategy |", "random-play table", raw)


def expected_random_row(runs, ray_runs, strategy):
    """{column: (text, misses a goal?)} computed here from random_summary.json's runs,
    independently of scripts/random_sets.py."""
    judged = sum(r["judged_frames"] for r in runs)
    bad = sum(r["bad_shot_frames"] for r in runs)
    pooled = bad / judged if judged else 0.0
    worst = max(runs, key=lambda r: r["bad_shot_fraction"])
    cuts = sum(r["cuts"] for r in runs)
    pen = sum(r["penetrating_frames"] for r in runs)
    nonfinite = sum(r["non_finite_values"] for r in runs)
    rev = [r["distance_reversals_per_s"] for r in runs]
    judged_rev = [r["judged_reversals_per_s"] for r in runs]
    out = {"runs": (str(len(runs)), False), "judged frames": (str(judged), False),
           "bad shots (%)": (f"{100 * pooled:.2f}", pooled > 0.02),
           "worst run's bad shots (%, level)":
               (f"{100 * worst['bad_shot_fraction']:.2f} ({worst['level']})", False),
           "longest bad stretch (s)":
               (f"{max(r['longest_bad_shot_s'] for r in runs):.2f}", False),
           "cuts": (str(cuts), cuts > 0),
           "penetrating frames (> 1 cm)": (str(pen), pen > 0),
           "max penetration (m)": (f"{max(r['max_penetration_m'] for r in runs):.3f}", False),
           "stuck, max (s)": (f"{max(r['stuck_time_s'] for r in runs):.2f}", False),
           "reversals/s, mean": (f"{sum(rev) / len(rev):.2f}", False),
           "reversals/s, max": (f"{max(rev):.2f}", False),
           "judged reversals/s, mean": (f"{sum(judged_rev) / len(judged_rev):.2f}", False),
           "judged reversals/s, max": (f"{max(judged_rev):.2f}", False),
           "non-finite values": (str(nonfinite), nonfinite > 0)}
    ray_pooled = (sum(r["bad_shot_frames"] for r in ray_runs)
                  / max(1, sum(r["judged_frames"] for r in ray_runs)))
    better = pooled < ray_pooled
    out["fewer bad shots than ray"] = (
        "—" if strategy == "ray" else
        f"{'yes' if better else 'no'} (ray {100 * ray_pooled:.2f} %)",
        strategy != "ray" and not better)
    meets = not any(m for _, m in out.values())
    return out, meets


def check_random_sheet(out, ci):
    """The CI set's contact sheet: at most 6 pairs (smart, ray), each a bad frame of its
    level's smart run, valid PNGs of the stated size; "No bad shots" when there are none."""
    page = open(os.path.join(out, "report.html")).read()
    m = re.search(r"<h3 id='sheet-random-ci'>(.*?)(?=<h2|<h3|</body>)", page, re.S)
    if not m:
        fail("report.html has no random-play contact sheet (id sheet-random-ci)")
    sheet = m.group(1)
    smart_runs = [r for r in ci["runs"] if r["strategy"] == "smart"]
    stretches, bad_times = 0, {}
    for r in smart_runs:
        st, rows = bad_stretches(os.path.join(r["out"], "telemetry.csv"))
        stretches += len(st)
        bad_times[r["level"]] = {f"{float(x['time']):.3f}" for a, b in st for x in rows[a:b + 1]}
    imgs = re.findall(r"<img src='([^']+)' width='(\d+)' height='(\d+)' alt='([^']*)'>", sheet)
    if stretches == 0:
        if "No bad shots" not in sheet or imgs:
            fail("the CI set has no bad shot under smart; its sheet should say so, show none")
        return 0
    if len(imgs) != 2 * min(6, stretches):
        fail(f"random-play sheet: {len(imgs)} pictures for {stretches} bad stretches")
    for i, (src, w, h, alt) in enumerate(imgs):
        path = os.path.join(out, urllib.parse.unquote(src))
        if not os.path.isfile(path):
            fail(f"random-play sheet: picture {src} is missing")
        if png_size(path) != (int(w), int(h)):
            fail(f"{src} is {png_size(path)}, the page says {w}x{h}")
        am = re.match(r"(\S+) under (\S+) at (\d+\.\d{3}) s$", htmllib.unescape(alt))
        if not am:
            fail(f"random-play sheet: picture {src} has the alt text {alt!r}")
        level, strat, t = am.groups()
        if strat != ("smart" if i % 2 == 0 else "ray"):
            fail(f"random-play sheet: picture {i} ({src}) is under {strat}; pairs are smart, ray")
        if src.split("/")[:4] != ["sheets", "random-ci", level, strat]:
            fail(f"random-play sheet: {src} is not in sheets/random-ci/{level}/{strat}/")
        if t not in bad_times.get(level, ()):
            fail(f"random-play sheet: {src} shows {level} at {t} s, not a bad frame of its "
                 "smart run")
    return len(imgs) // 2


def writes_the_random_section(args):
    out = os.path.join(args.work, "random")
    shutil.rmtree(out, ignore_errors=True)
    script = os.path.join(args.source, "scripts", "situations", "h_same_height.yaml")
    proc = run_report(args, "--gamecam", args.gamecam, "--strategies",
                      ",".join(RANDOM_STRATEGIES), "--scripts", script, "--out", out,
                      "--random-ci-seeds", "1-2", "--random-minutes", "0.2",
                      "--validation-seeds", "101-102", "-q")
    if proc.returncode != 0:
        fail(f"scripts/report exited {proc.returncode}")
    summaries = {}
    for key, seeds, play_seed, tour in (("ci", [1, 2], 1, True),
                                        ("validation", [101, 102], 2, False)):
        with open(os.path.join(out, "random", key, "random_summary.json")) as f:
            s = json.load(f)
        got = (s["level_seeds"], s["play_seed"], s["tour"], s["strategies"], s["minutes"])
        want = (seeds, play_seed, tour, RANDOM_STRATEGIES, 0.2)
        if got != want:
            fail(f"{key}: random_summary.json has (seeds, play seed, tour, strategies, "
                 f"minutes) {got}, expected {want}")
        summaries[key] = s
    md = open(os.path.join(out, "report.md")).read()
    section = md[md.find("## Random play"):md.find("## The thesis's claims")]
    if not section.startswith("## Random play"):
        fail("report.md has no '## Random play' section before the claims")
    for words in ("never tuned against", "CI set: level seeds 1-2 (2 levels and the tour's "
                  "level), play seed 1, 0.2 min", "validation set: level seeds 101-102 "
                  "(2 levels), play seed 2", "bad shots at most 2 %"):
        if words not in section:
            fail(f"the random-play section does not say '{words}'")
    header, rows = random_table(os.path.join(out, "report.md"))
    raw_rows = random_table(os.path.join(out, "report.md"), raw=True)[1]
    want = [(g, s) for g, _, _ in RANDOM_GROUPS for s in RANDOM_STRATEGIES]
    if [(r[0], r[1]) for r in rows] != want:
        fail(f"random-play rows {[(r[0], r[1]) for r in rows]}, expected {want}")
    col = {h: i for i, h in enumerate(header)}
    for row, raw in zip(rows, raw_rows):
        group, strat = row[0], row[1]
        key, tour = next((k, t) for g, k, t in RANDOM_GROUPS if g == group)
        pick = lambda s: [r for r in summaries[key]["runs"]  # noqa: E731
                          if r["strategy"] == s and (r["seed"] is None) == tour]
        runs = pick(strat)
        if len(runs) != (1 if tour else 2):
            fail(f"{group}: {len(runs)} runs of {strat} in random_summary.json")
        expected, meets = expected_random_row(runs, pick("ray"), strat)
        for column, (text, misses) in expected.items():
            if column not in col:
                fail(f"random-play table has no column '{column}' (columns: {header})")
            if row[col[column]] != text:
                fail(f"{group} / {strat}: '{column}' is {row[col[column]]}, "
                     f"random_summary.json gives {text}")
            if raw[col[column]].startswith("**") != misses:
                fail(f"{group} / {strat}: '{column}' {raw[col[column]]} is "
                     f"{'not ' if misses else ''}bold but {'misses' if misses else 'meets'} "
                     "the goal")
        goal = row[col["goal"]]
        if (goal == "pass") != meets or (not meets and not goal.startswith("fail: ")):
            fail(f"{group} / {strat}: goal cell '{goal}' but the figures "
                 f"{'meet' if meets else 'miss'} the goals")
    page = open(os.path.join(out, "report.html")).read()
    if "<h2 id='random-play'>Random play</h2>" not in page or "never tuned against" not in page:
        fail("report.html has no random-play section")
    html_rows = re.findall(r"<tr[^>]*><td>((?:CI|validation) set, [^<]*)</td><td>([^<]*)</td>",
                           page)
    if html_rows != want:
        fail(f"report.html's random-play rows {html_rows}, expected {want}")
    pairs = check_random_sheet(out, summaries["ci"])
    print(f"ok ({pairs} random-play contact-sheet pairs)")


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
    elif args.case == "WritesTheRandomPlaySection":
        writes_the_random_section(args)
    elif args.case == "ExitsTwoForBadValidationSeeds":
        expect_exit_two(args, ["--gamecam", args.gamecam, "--validation-seeds", "150-101",
                               "--scripts", *one, "--out", out], ["--validation-seeds", "150-101"])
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
