#!/usr/bin/python3
"""Runs every situation script (and the tour) under every camera avoidance strategy
headless and writes the measured table, the goal check, one plot per script and the
thesis's chapter-4 claims checked against the numbers.

    scripts/report [--gamecam PATH] [--strategies a,b,...] [--scripts FILE...]
                   [--out out/report] [--jobs 2] [--no-sheets] [--no-random]
                   [--validation-seeds 101-150] [--quiet]

Writes OUT/report.md, OUT/report.html, OUT/<script>.png (one per script, linked
relatively from the page), OUT/runs/<script>/<strategy>/{telemetry.csv,summary.json} and the
contact sheets' pictures OUT/sheets/<script>/<strategy>/at_<time>.png (--no-sheets: none).
The random-play sets (issue 13; --no-random: none) go to OUT/random/ci (`gamecam random
--level-seeds 1-20 --tour`, the CI set) and OUT/random/validation (`--level-seeds 101-150
--play-seed 2`, never tuned against), their contact sheet to OUT/sheets/random-ci/.
Exit codes: 0 written, 2 gamecam missing, a run failed or bad arguments.

Uses Debian's /usr/bin/python3 (python3-matplotlib, listed in scripts/install-deps).
"""

import argparse
import concurrent.futures
import csv
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import contact_sheets
import random_sets

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# The goal (issue 6, item 2), applied to every script x strategy.
GOAL_LONGEST_OCCLUDED_S = 0.25  # longest occluded stretch at most this
GOAL_PENETRATING_FRAMES = 0     # no frame deeper than 1 cm (gamecam's threshold)
GOAL_STUCK_S = 0.0              # never stuck
GOAL_REVERSALS_PER_S = 1.0      # at most one camera-player distance reversal per second

# The shot goal, applied to every script x strategy (gamecam's shot judgement, summary.json).
GOAL_BAD_SHOT_FRACTION = 0.01   # bad shots at most 1 % of the judged frames
GOAL_LONGEST_BAD_SHOT_S = 0.25  # longest stretch of consecutive bad shots at most this
GOAL_CUTS = 0                   # no frame accelerating > 5,000 m/s^2 outside first person

# Rules of the claim verdicts (stated in the report next to each verdict).
STAYS_OCCLUDED_S = 1.0   # an occluded stretch longer than this "stays" occluded
GETS_STUCK_S = 0.25      # stuck for at least this long "gets stuck" (a passing stop is shorter)
OSCILLATES_PER_S = 1.0   # more distance reversals per second than this "oscillates"

# gamecam's metric thresholds (game/demo/telemetry.h MetricThresholds), for the per-frame
# series the report derives from telemetry.csv (stuck intervals, windowed reversals).
PENETRATING_DEPTH_M = 0.01
STUCK_DISTANCE_M = 0.5
STUCK_SPEED_M_S = 0.1
STUCK_STRETCH_S = 0.1
REVERSAL_AMPLITUDE_M = 0.05

BASE_STRATEGIES = ["none", "ray", "sphere", "ray+sphere"]
THESIS_STRATEGIES = BASE_STRATEGIES
COLOURS = {"none": "#7f7f7f", "ray": "#1f77b4", "sphere": "#ff7f0e",
           "ray+sphere": "#2ca02c", "smart": "#d62728"}
EXTRA_COLOURS = ["#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"]
LINESTYLES = {"none": ":", "ray": "-", "sphere": "--", "ray+sphere": "-.", "smart": "-"}

# The thesis's figures per situation script (assets/README.md, "Situations").
SITUATIONS = {
    "a_ledge": "fig. 4.1 a / 4.3 a: the player drops off a ledge",
    "b_under_object": "fig. 4.1 b / 4.3 b: the player walks under an object",
    "c_corner": "fig. 4.1 c / 4.5 c: under a block and out past its corner",
    "d_backwards_object": "fig. 4.1 d / 4.3 c: backing up against an object",
    "e_backwards_wall": "fig. 4.1 e / 4.3 d / 4.5 a: backing up against a wall",
    "f_angle_floor": "fig. 4.1 f / 4.3 e / 4.5 b: lowering the camera angle below the floor",
    "g_mode_switch": "fig. 4.1 g / 4.5 d: mode switch with an object in between",
    "h_same_height": "ch. 4.1 / fig. 4.5 e: an object at camera height",
    "tour": "the tour: every feature of the courtyard level, all three modes",
}

# Windows of the tour where the player stands in a feature (assets/README.md coordinates):
# name -> (script, description, predicate on a telemetry row).
WINDOWS = {
    "acute_corner": ("tour", "the tour's 60 deg corner (player x >= 21.5, -25 <= z <= -19)",
                     lambda r: r["player_x"] >= 21.5 and -25 <= r["player_z"] <= -19),
    "l_corridor": ("tour", "the tour's narrow L corridor corner (player 7 <= x <= 10.5, "
                   "3 <= z <= 12.5)",
                   lambda r: 7 <= r["player_x"] <= 10.5 and 3 <= r["player_z"] <= 12.5),
    "tour_ledge": ("tour", "the tour's 3 m ledge, east yard below it, until the mode "
                   "switch at 59 s (player x >= 18, 22.5 <= z <= 25.5, y < 0.5)",
                   lambda r: r["player_x"] >= 18 and 22.5 <= r["player_z"] <= 25.5
                   and r["player_y"] < 0.5 and r["time"] < 59.0),
}

METRIC_COLUMNS = [
    # (header, summary key, format)
    ("occluded fraction", "occluded_fraction", "{:.3f}"),
    ("longest occluded (s)", "longest_occluded_s", "{:.2f}"),
    ("penetrating frames (> 1 cm)", "penetrating_frames", "{:d}"),
    ("max penetration (m)", "max_penetration_m", "{:.3f}"),
    ("stuck (s)", "stuck_time_s", "{:.2f}"),
    ("reversals/s", "distance_reversals_per_s", "{:.2f}"),
    ("max jerk (m/s³)", "max_jerk_m_s3", "{:.0f}"),
]


SHOT_COLUMNS = [
    # (header, summary key, format, shot-goal criterion it belongs to)
    ("bad-shot fraction", "bad_shot_fraction", "{:.3f}", "bad shots"),
    ("longest bad shot (s)", "longest_bad_shot_s", "{:.2f}", "bad stretch"),
    ("cuts", "cuts", "{:d}", "cuts"),
    ("max acceleration outside FP (m/s²)", "max_judged_acceleration_m_s2", "{:.0f}", None),
    ("mean seen fraction", "mean_seen_fraction", "{:.3f}", None),
]


class ReportError(Exception):
    """A failure the user must fix: printed, exit code 2."""


# ---------------------------------------------------------------------------------------
# Running gamecam


def find_gamecam(explicit):
    if explicit:
        path = os.path.abspath(explicit)
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            raise ReportError(f"--gamecam {explicit}: no executable there; build it with "
                              "`cmake --build build --target gamecam` or pass its path")
        return path
    for candidate in (os.path.join(REPO, "build", "game", "demo", "gamecam"),):
        if os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    found = shutil.which("gamecam")
    if found:
        return found
    raise ReportError("gamecam not found (looked in build/game/demo/gamecam and on PATH): "
                      "build it with `cmake --preset default && cmake --build --preset "
                      "default --target gamecam`, or pass --gamecam PATH")


def play_command(gamecam, script, strategy, out_dir):
    return [gamecam, "play", script, "--no-render", "--avoidance", strategy,
            "--out", out_dir, "-q"]


def detect_strategies(gamecam, probe_script):
    """Every name `gamecam play --help` lists for --avoidance; if the help text has no
    list, the thesis's four plus `smart` when gamecam accepts it (found by trying)."""
    try:
        proc = subprocess.run([gamecam, "play", "--help"], capture_output=True, text=True,
                              timeout=60)
    except OSError as e:
        raise ReportError(f"cannot run {gamecam}: {e}")
    m = re.search(r"--avoidance\b[^\n]*?avoidance:\s*([A-Za-z0-9_+\-]+(?:\|[A-Za-z0-9_+\-]+)+)",
                  proc.stdout + proc.stderr)
    if m:
        return m.group(1).split("|"), True
    names = list(BASE_STRATEGIES)
    with tempfile.TemporaryDirectory(prefix="gamecam-report-probe-") as tmp:
        probe = subprocess.run(play_command(gamecam, probe_script, "smart", tmp),
                               capture_output=True, text=True, timeout=600)
        if probe.returncode == 0:
            names.append("smart")
    return names, False


def run_one(gamecam, script, strategy, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    cmd = play_command(gamecam, script, strategy, out_dir)
    proc = subprocess.run(cmd, capture_output=True, text=True)
    return cmd, proc


# ---------------------------------------------------------------------------------------
# Reading the results


def read_telemetry(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = []
        for rec in reader:
            row = {}
            for k, v in rec.items():
                if k in ("mode", "avoidance", "shot_fault"):
                    row[k] = v
                elif k in ("frame", "occluded", "sphere_contacts", "bad_shot"):
                    row[k] = int(v)
                else:
                    row[k] = float(v)
            rows.append(row)
    if len(rows) < 2:
        raise ReportError(f"{path}: fewer than two telemetry rows")
    return rows


def distance(r):
    return ((r["cam_x"] - r["focus_x"]) ** 2 + (r["cam_y"] - r["focus_y"]) ** 2
            + (r["cam_z"] - r["focus_z"]) ** 2) ** 0.5


def stuck_flags(rows, dt):
    """Per frame: counted as stuck by gamecam's rule (telemetry.cpp summarize()): held (far
    from the desired position and slow) in a stretch of at least STUCK_STRETCH_S."""
    held = [False]
    for prev, r in zip(rows, rows[1:]):
        speed = ((r["cam_x"] - prev["cam_x"]) ** 2 + (r["cam_y"] - prev["cam_y"]) ** 2
                 + (r["cam_z"] - prev["cam_z"]) ** 2) ** 0.5 / dt
        off = ((r["cam_x"] - r["des_x"]) ** 2 + (r["cam_y"] - r["des_y"]) ** 2
               + (r["cam_z"] - r["des_z"]) ** 2) ** 0.5
        held.append(off > STUCK_DISTANCE_M and speed < STUCK_SPEED_M_S)
    flags, start = list(held), 0
    for i in range(len(held) + 1):
        if i < len(held) and held[i]:
            continue
        if (i - start) * dt < STUCK_STRETCH_S - 1e-6:
            flags[start:i] = [False] * (i - start)
        start = i + 1
    return flags


def count_reversals(xs, amplitude=REVERSAL_AMPLITUDE_M):
    """gamecam's countReversals (telemetry.cpp): changes between rising and falling,
    each move at least `amplitude` long."""
    if not xs:
        return 0
    reversals, direction = 0, 0
    hi = lo = extreme = xs[0]
    for v in xs:
        if direction == 0:
            hi, lo = max(hi, v), min(lo, v)
            if hi - lo >= amplitude:
                direction = 1 if v == hi else -1
                extreme = v
        elif direction == 1:
            if v > extreme:
                extreme = v
            elif extreme - v >= amplitude:
                reversals, direction, extreme = reversals + 1, -1, v
        else:
            if v < extreme:
                extreme = v
            elif v - extreme >= amplitude:
                reversals, direction, extreme = reversals + 1, 1, v
    return reversals


def intervals(times, flags, dt):
    """(start, width) of each run of True flags."""
    out, start = [], None
    for t, f in zip(times, flags):
        if f and start is None:
            start = t
        elif not f and start is not None:
            out.append((start, t - start))
            start = None
    if start is not None:
        out.append((start, times[-1] + dt - start))
    return out


class Run:
    """One script under one strategy: summary.json, telemetry.csv and derived series."""

    def __init__(self, name, strategy, out_dir):
        self.name, self.strategy, self.dir = name, strategy, out_dir
        with open(os.path.join(out_dir, "summary.json")) as f:
            self.summary = json.load(f)
        self.rows = read_telemetry(os.path.join(out_dir, "telemetry.csv"))
        self.dt = self.rows[1]["time"] - self.rows[0]["time"]
        self.times = [r["time"] for r in self.rows]
        self.distances = [distance(r) for r in self.rows]
        self.stuck = stuck_flags(self.rows, self.dt)
        mine = count_reversals(self.distances)
        theirs = round(self.summary["distance_reversals_per_s"] * self.summary["duration_s"])
        self.reversals = theirs
        if mine != theirs:  # the derived series must agree with gamecam's own summary
            print(f"report: warning: {name}/{strategy}: {mine} reversals from telemetry, "
                  f"summary says {theirs}", file=sys.stderr)

    def metric(self, key):
        return self.summary[key]

    def longest_run(self, predicate):
        """Longest stretch (s) of consecutive frames for which predicate(row) holds."""
        best = run = 0
        for r in self.rows:
            run = run + 1 if predicate(r) else 0
            best = max(best, run)
        return best * self.dt

    def approach_reversals(self, predicate=lambda r: True):
        """Reversals (same hysteresis) of the camera's distance to its desired position:
        the approach turned back, i.e. a bump."""
        gaps = [((r["cam_x"] - r["des_x"]) ** 2 + (r["cam_y"] - r["des_y"]) ** 2
                 + (r["cam_z"] - r["des_z"]) ** 2) ** 0.5 for r in self.rows if predicate(r)]
        return count_reversals(gaps)

    def window(self, predicate):
        """(reversal count, seconds) over the frames the predicate holds, per contiguous run."""
        count, frames, run = 0, 0, []
        for r, d in zip(self.rows, self.distances):
            if predicate(r):
                run.append(d)
            elif run:
                count, frames, run = count + count_reversals(run), frames + len(run), []
        if run:
            count, frames = count + count_reversals(run), frames + len(run)
        return count, frames * self.dt

    def goal(self):
        """(passed?, list of the failed criteria as text), per the issue's goal."""
        s, failed = self.summary, []
        if s["longest_occluded_s"] > GOAL_LONGEST_OCCLUDED_S + 1e-9:
            failed.append(f"occluded {s['longest_occluded_s']:.2f} s")
        if s["penetrating_frames"] > GOAL_PENETRATING_FRAMES:
            failed.append(f"{s['penetrating_frames']} frames > 1 cm")
        if s["stuck_time_s"] > GOAL_STUCK_S + 1e-9:
            failed.append(f"stuck {s['stuck_time_s']:.2f} s")
        if s["distance_reversals_per_s"] > GOAL_REVERSALS_PER_S + 1e-9:
            failed.append(f"{s['distance_reversals_per_s']:.2f} reversals/s")
        return not failed, failed

    def shot_criteria(self):
        """Each criterion of the shot goal: passed?"""
        s = self.summary
        return {
            "bad shots": s["bad_shot_fraction"] <= GOAL_BAD_SHOT_FRACTION + 1e-9,
            "bad stretch": s["longest_bad_shot_s"] <= GOAL_LONGEST_BAD_SHOT_S + 1e-9,
            "cuts": s["cuts"] <= GOAL_CUTS,
            "penetration": s["penetrating_frames"] <= GOAL_PENETRATING_FRAMES,
            "stuck": s["stuck_time_s"] <= GOAL_STUCK_S + 1e-9,
        }

    def shot_goal(self):
        """(passed?, list of the failed shot-goal criteria as text)."""
        s, crit = self.summary, self.shot_criteria()
        texts = {"bad shots": f"{100 * s['bad_shot_fraction']:.1f} % bad shots",
                 "bad stretch": f"bad {s['longest_bad_shot_s']:.2f} s",
                 "cuts": f"{s['cuts']} cuts",
                 "penetration": f"{s['penetrating_frames']} frames > 1 cm",
                 "stuck": f"stuck {s['stuck_time_s']:.2f} s"}
        failed = [texts[k] for k, ok in crit.items() if not ok]
        return not failed, failed

    def goal_criteria(self):
        """Each of the four goal criteria: passed?"""
        s = self.summary
        return {
            "occlusion": s["longest_occluded_s"] <= GOAL_LONGEST_OCCLUDED_S + 1e-9,
            "penetration": s["penetrating_frames"] <= GOAL_PENETRATING_FRAMES,
            "stuck": s["stuck_time_s"] <= GOAL_STUCK_S + 1e-9,
            "reversals": s["distance_reversals_per_s"] <= GOAL_REVERSALS_PER_S + 1e-9,
        }


# ---------------------------------------------------------------------------------------
# The thesis's claims, each verdict computed from the metrics by a stated rule


class Claim:
    def __init__(self, text, ref, rule):
        self.text, self.ref, self.rule = text, ref, rule
        self.evidence, self.figures = [], []
        self.verdict, self.why = "not measured", ""


def evaluate_claims(runs, names, strategies):
    def get(name, strategy):
        return runs.get((name, strategy))

    def missing(claim, needs):
        claim.verdict = "not measured"
        claim.why = "needs " + ", ".join(f"{n} under {s}" for n, s in needs)
        return claim

    situations = [n for n in names if n != "tour"]
    claims = []

    # 1. Ray never stays occluded.
    tpc = lambda r: r["occluded"] == 1 and r["mode"] == "third_person"  # noqa: E731
    c = Claim("Ray only: the camera never stays occluded.", "ch. 4.3, 4.5, 5",
              f"agrees when, under ray, no script has an occluded stretch longer than "
              f"{STAYS_OCCLUDED_S:g} s (the thesis itself allows a short occlusion); partly "
              "when that holds in third person, the mode whose ray guards the line of sight "
              "(the isometric ray only keeps a clearance, first person has none), but not in "
              "the other modes; disagrees when it stays occluded in third person")
    ray_runs = [get(n, "ray") for n in names if get(n, "ray")]
    if not ray_runs:
        claims.append(missing(c, [("any script", "ray")]))
    else:
        all_modes = {r.name: r.metric("longest_occluded_s") for r in ray_runs}
        third = {r.name: r.longest_run(tpc) for r in ray_runs}
        c.evidence.append("longest occluded stretch under ray, third person: " + ", ".join(
            f"{n} {v:.2f} s" for n, v in third.items()))
        c.evidence.append("all modes: " + ", ".join(f"{n} {v:.2f} s"
                                                   for n, v in all_modes.items()))
        within_goal = [n for n, v in all_modes.items()
                       if v <= GOAL_LONGEST_OCCLUDED_S + 1e-9]
        c.evidence.append(f"{len(within_goal)} of {len(ray_runs)} scripts also meet the "
                          f"goal's {GOAL_LONGEST_OCCLUDED_S:g} s in all modes")
        stays_third = [n for n, v in third.items() if v > STAYS_OCCLUDED_S]
        stays_all = [n for n, v in all_modes.items() if v > STAYS_OCCLUDED_S]
        if stays_third:
            c.verdict = "disagrees"
            c.why = "stays occluded in third person in " + ", ".join(stays_third)
        elif stays_all:
            c.verdict = "partly"
            c.why = ("never longer than %.2f s in third person, but stays occluded in "
                     "another mode in %s" % (max(third.values()), ", ".join(stays_all)))
        else:
            worst = max(all_modes, key=all_modes.get)
            c.verdict = "agrees"
            c.why = f"the longest stretch is {all_modes[worst]:.2f} s ({worst})"
        c.figures = stays_third or stays_all or [max(all_modes, key=all_modes.get)]
        claims.append(c)

    # 2. Ray may pass through geometry at a ledge / under an object / at a corner /
    #    backing against an object.
    for name, where, ref in (("a_ledge", "at a ledge", "fig. 4.3 a, ch. 4.5"),
                             ("b_under_object", "under an object", "fig. 4.3 b"),
                             ("c_corner", "at the corner of an object", "ch. 5"),
                             ("d_backwards_object", "backing up against an object",
                              "fig. 4.3 c")):
        c = Claim(f"Ray only: the camera may pass through geometry {where}.", ref,
                  "agrees when, under ray, at least one frame penetrates more than 1 cm "
                  f"in {name}")
        r, n = get(name, "ray"), get(name, "none")
        if not r:
            claims.append(missing(c, [(name, "ray")]))
            continue
        c.evidence.append(f"ray: {r.metric('penetrating_frames')} frames > 1 cm, max "
                          f"{r.metric('max_penetration_m'):.3f} m")
        if n:
            c.evidence.append(f"none: {n.metric('penetrating_frames')} frames > 1 cm, max "
                              f"{n.metric('max_penetration_m'):.3f} m")
        c.verdict = "agrees" if r.metric("penetrating_frames") > 0 else "disagrees"
        c.why = ("the ray's camera passes through" if c.verdict == "agrees" else
                 "the ray's camera stays clear of the geometry")
        c.figures = [name]
        claims.append(c)

    # 3. Ray fully resolves backing against a wall and lowering the angle.
    for name, what, ref in (("e_backwards_wall", "backing up against a wall", "fig. 4.3 d"),
                            ("f_angle_floor", "lowering the camera angle", "fig. 4.3 e")):
        c = Claim(f"Ray only fully resolves {what}.", ref,
                  f"agrees when, under ray in {name}, no frame penetrates more than 1 cm and "
                  f"no occluded stretch is longer than {GOAL_LONGEST_OCCLUDED_S:g} s")
        r = get(name, "ray")
        if not r:
            claims.append(missing(c, [(name, "ray")]))
            continue
        pen, occ = r.metric("penetrating_frames"), r.metric("longest_occluded_s")
        c.evidence.append(f"ray: {pen} frames > 1 cm (max {r.metric('max_penetration_m'):.3f} m),"
                          f" longest occluded {occ:.2f} s")
        ok = pen == 0 and occ <= GOAL_LONGEST_OCCLUDED_S + 1e-9
        c.verdict = "agrees" if ok else "disagrees"
        c.why = "resolved" if ok else "not fully resolved"
        c.figures = [name]
        claims.append(c)

    # 4. Sphere avoids penetration.
    c = Claim("Sphere only: collision response keeps the camera out of the geometry.",
              "ch. 4.4, 4.5",
              "agrees when, under sphere, no script has a frame deeper than 1 cm; partly "
              "when it only lowers the maximum penetration below none's in every script "
              "where none penetrates; disagrees otherwise")
    sph = [(get(n, "sphere"), get(n, "none")) for n in names if get(n, "sphere")]
    if not sph:
        claims.append(missing(c, [("any script", "sphere")]))
    else:
        c.evidence.append("under sphere: " + ", ".join(
            f"{s.name} {s.metric('penetrating_frames')} frames, max "
            f"{s.metric('max_penetration_m'):.3f} m" for s, _ in sph))
        deep = [s for s, _ in sph if s.metric("penetrating_frames") > 0]
        lowered = all(s.metric("max_penetration_m") < n.metric("max_penetration_m")
                      for s, n in sph if n and n.metric("penetrating_frames") > 0)
        if not deep:
            c.verdict, c.why = "agrees", "no frame deeper than 1 cm anywhere"
        elif lowered and all(n for _, n in sph):
            c.verdict = "partly"
            c.why = ("penetrates in " + ", ".join(s.name for s in deep)
                     + ", but less deep than none everywhere")
        else:
            c.verdict = "disagrees"
            c.why = "penetrates in " + ", ".join(s.name for s in deep)
        c.figures = [s.name for s in deep] or [s.name for s, _ in sph][:1]
        claims.append(c)

    for name, what, ref in (("e_backwards_wall", "out of the wall it backs against",
                             "fig. 4.5 a"),
                            ("f_angle_floor", "above the floor when the angle is lowered",
                             "fig. 4.5 b")):
        c = Claim(f"Sphere only keeps the camera {what}.", ref,
                  f"agrees when, under sphere in {name}, no frame penetrates more than 1 cm")
        s = get(name, "sphere")
        if not s:
            claims.append(missing(c, [(name, "sphere")]))
            continue
        c.evidence.append(f"sphere: {s.metric('penetrating_frames')} frames > 1 cm, max "
                          f"{s.metric('max_penetration_m'):.3f} m")
        n = get(name, "none")
        if n:
            c.evidence.append(f"none: {n.metric('penetrating_frames')} frames > 1 cm, max "
                              f"{n.metric('max_penetration_m'):.3f} m")
        c.verdict = "agrees" if s.metric("penetrating_frames") == 0 else "disagrees"
        c.why = "kept out" if c.verdict == "agrees" else "penetrates"
        c.figures = [name]
        claims.append(c)

    # 5. Sphere gets stuck: corner, mode switch, same-height object.
    for name, where, ref in (("c_corner", "at the corner of an object", "fig. 4.5 c, ch. 4.5"),
                             ("g_mode_switch", "on a mode switch with an object in between",
                              "fig. 4.5 d"),
                             ("h_same_height", "at an object at camera height", "fig. 4.5 e")):
        c = Claim(f"Sphere only: the camera gets stuck {where}.", ref,
                  f"agrees when, under sphere in {name}, the stuck time (more than "
                  f"{STUCK_DISTANCE_M:g} m from the desired position while slower than "
                  f"{STUCK_SPEED_M_S:g} m/s) is at least {GETS_STUCK_S:g} s and longer than "
                  "under none")
        s, n = get(name, "sphere"), get(name, "none")
        if not s or not n:
            claims.append(missing(c, [(name, "sphere"), (name, "none")]))
            continue
        st, nt = s.metric("stuck_time_s"), n.metric("stuck_time_s")
        c.evidence.append(f"stuck: sphere {st:.2f} s, none {nt:.2f} s")
        c.verdict = "agrees" if st >= GETS_STUCK_S and st > nt else "disagrees"
        c.why = "stuck" if c.verdict == "agrees" else "not stuck"
        c.figures = [name]
        claims.append(c)

    c = Claim("With the ray as well, the camera does not get stuck at the corner.",
              "fig. 4.5 c",
              f"agrees when, under ray+sphere in c_corner, the stuck time is below "
              f"{GETS_STUCK_S:g} s")
    rs = get("c_corner", "ray+sphere")
    if not rs:
        claims.append(missing(c, [("c_corner", "ray+sphere")]))
    else:
        c.evidence.append(f"stuck: ray+sphere {rs.metric('stuck_time_s'):.2f} s"
                          + (f", sphere {get('c_corner', 'sphere').metric('stuck_time_s'):.2f} s"
                             if get("c_corner", "sphere") else ""))
        c.verdict = "agrees" if rs.metric("stuck_time_s") < GETS_STUCK_S else "disagrees"
        c.why = "not stuck" if c.verdict == "agrees" else "stuck"
        c.figures = ["c_corner"]
        claims.append(c)

    # 6. Penalty forces make the camera oscillate in corners.
    c = Claim("Collision response: forced into a corner, the camera oscillates "
              "(sphere only, in sharp corners).", "ch. 4.5",
              "oscillating: the camera-player distance reverses (>= "
              f"{REVERSAL_AMPLITUDE_M * 100:g} cm swings) more than {OSCILLATES_PER_S:g} time(s) "
              "per second, and more often than the same setting without the sphere (sphere "
              "against none, ray+sphere against ray), over a whole script or in one of the "
              "tour's sharp corners; agrees when sphere oscillates somewhere, partly when only "
              "ray+sphere does (the ray pulls the camera into the corner), disagrees when "
              "neither does")
    pairs = [(w, without) for w, without in (("sphere", "none"), ("ray+sphere", "ray"))
             if w in strategies and without in strategies]
    if not pairs:
        claims.append(missing(c, [("any script", "sphere and none, or ray+sphere and ray")]))
    else:
        hits = {w: [] for w, _ in pairs}
        for w, without in pairs:
            for n in names:
                a, b = get(n, w), get(n, without)
                ra, rb = a.metric("distance_reversals_per_s"), b.metric(
                    "distance_reversals_per_s")
                if ra > OSCILLATES_PER_S and ra > rb:
                    hits[w].append(n)
                    c.evidence.append(f"{n}: {w} {ra:.2f} reversals/s, {without} {rb:.2f}/s")
                    c.figures.append(n)
            if get("tour", w) and get("tour", without):
                for wname in ("acute_corner", "l_corridor"):
                    _, desc, pred = WINDOWS[wname]
                    ac, secs = get("tour", w).window(pred)
                    bc, _ = get("tour", without).window(pred)
                    ra, rb = (ac / secs, bc / secs) if secs > 0 else (0.0, 0.0)
                    c.evidence.append(f"{desc}: {w} {ac} reversals in {secs:.1f} s "
                                      f"({ra:.2f}/s), {without} {bc} ({rb:.2f}/s)")
                    if ra > OSCILLATES_PER_S and ra > rb:
                        hits[w].append(wname)
                        c.figures.append("tour")
        if not any(hits.values()):
            c.evidence.append("no script oscillates above the threshold with the sphere on")
        c.figures = list(dict.fromkeys(c.figures))
        if hits.get("sphere"):
            c.verdict, c.why = "agrees", "sphere oscillates in " + ", ".join(hits["sphere"])
        elif hits.get("ray+sphere"):
            c.verdict = "partly"
            c.why = ("sphere alone does not oscillate"
                     + ("" if "sphere" in hits else " (not run)")
                     + "; ray+sphere does in " + ", ".join(hits["ray+sphere"]))
        else:
            c.verdict, c.why = "disagrees", "no oscillation measured"
        claims.append(c)

    # 7. Ray+sphere bumps off a ledge.
    c = Claim("Ray and sphere together: the camera bumps off the ledge.", "ch. 4.5",
              "agrees when, under ray+sphere in a_ledge, the camera's approach to its desired "
              "position turns back (its distance to it reverses by >= "
              f"{REVERSAL_AMPLITUDE_M * 100:g} cm) more often than under ray; the camera-player "
              "distance hardly shows a bump, as the camera keeps closing in horizontally")
    rs, r = get("a_ledge", "ray+sphere"), get("a_ledge", "ray")
    if not rs or not r:
        claims.append(missing(c, [("a_ledge", "ray+sphere"), ("a_ledge", "ray")]))
    else:
        a, b = rs.approach_reversals(), r.approach_reversals()
        c.evidence.append(f"a_ledge, approach reversals: ray+sphere {a}, ray {b}")
        c.evidence.append(f"a_ledge, camera-player distance reversals: ray+sphere "
                          f"{rs.reversals}, ray {r.reversals}; max jerk ray+sphere "
                          f"{rs.metric('max_jerk_m_s3'):.0f} m/s³, ray "
                          f"{r.metric('max_jerk_m_s3'):.0f} m/s³")
        ts, tr = get("tour", "ray+sphere"), get("tour", "ray")
        if ts and tr:
            _, desc, pred = WINDOWS["tour_ledge"]
            c.evidence.append(f"{desc}: approach reversals ray+sphere "
                              f"{ts.approach_reversals(pred)}, ray {tr.approach_reversals(pred)}"
                              " (shown, not part of the rule)")
        c.verdict = "agrees" if a > b else "disagrees"
        c.why = "it bumps" if c.verdict == "agrees" else "no more bumps than ray"
        c.figures = ["a_ledge"]
        claims.append(c)

    # 8. Ray only is the best trade-off.
    present = [s for s in THESIS_STRATEGIES if s in strategies]
    c = Claim("Ray only is the best trade-off of the thesis's settings.", "ch. 4.5, 5",
              "agrees when ray passes more of the goal's criteria (occlusion <= 0.25 s, no "
              "frame > 1 cm, never stuck, <= 1 reversal/s; 4 per script) over all scripts "
              "than each other thesis setting; partly when it ties for the most")
    if "ray" not in present or len(present) < 2:
        claims.append(missing(c, [("every script", "ray and another thesis setting")]))
    else:
        scores = {}
        for strat in present:
            crit = [get(n, strat).goal_criteria() for n in names if get(n, strat)]
            scores[strat] = sum(sum(cr.values()) for cr in crit)
            per = {k: sum(cr[k] for cr in crit) for k in ("occlusion", "penetration",
                                                          "stuck", "reversals")}
            c.evidence.append(f"{strat}: {scores[strat]} of {4 * len(crit)} (occlusion "
                              f"{per['occlusion']}, penetration {per['penetration']}, stuck "
                              f"{per['stuck']}, reversals {per['reversals']})")
        for strat in strategies:
            if strat not in THESIS_STRATEGIES:
                crit = [get(n, strat).goal_criteria() for n in names if get(n, strat)]
                c.evidence.append(f"{strat} (not a thesis setting, outside the rule): "
                                  f"{sum(sum(cr.values()) for cr in crit)} of {4 * len(crit)}")
        best = max(scores.values())
        others = [s for s in present if s != "ray"]
        if scores["ray"] > max(scores[s] for s in others):
            c.verdict, c.why = "agrees", "ray passes the most"
        elif scores["ray"] == best:
            c.verdict = "partly"
            c.why = "ray ties with " + ", ".join(s for s in others if scores[s] == best)
        else:
            c.verdict = "disagrees"
            c.why = ", ".join(s for s in others if scores[s] == best) + " passes more"
        claims.append(c)

    # 9. No setting avoids occlusion and penetration and getting stuck.
    c = Claim("No setting of the thesis avoids occlusion and penetration and getting stuck "
              "in every situation.", "ch. 4.5 (issue 6)",
              "agrees when each thesis setting fails the goal's occlusion, penetration or "
              "stuck criterion in at least one situation script")
    if not present or not situations:
        claims.append(missing(c, [("the situation scripts", "the thesis settings")]))
    else:
        clean = []
        for strat in present:
            fails = [n for n in situations if get(n, strat) and not all(
                v for k, v in get(n, strat).goal_criteria().items() if k != "reversals")]
            c.evidence.append(f"{strat}: fails in {len(fails)} of "
                              f"{sum(1 for n in situations if get(n, strat))}"
                              + (f" ({', '.join(fails)})" if fails else ""))
            if not fails:
                clean.append(strat)
        for strat in strategies:
            if strat not in THESIS_STRATEGIES:
                fails = [n for n in situations if get(n, strat) and not all(
                    v for k, v in get(n, strat).goal_criteria().items() if k != "reversals")]
                c.evidence.append(f"{strat} (not a thesis setting): fails in {len(fails)}"
                                  + (f" ({', '.join(fails)})" if fails else ""))
        c.verdict = "disagrees" if clean else "agrees"
        c.why = (", ".join(clean) + " avoids all three") if clean else "every setting fails"
        claims.append(c)
    return claims


# ---------------------------------------------------------------------------------------
# Plots


def colour(strategy, strategies):
    if strategy in COLOURS:
        return COLOURS[strategy]
    extras = [s for s in strategies if s not in COLOURS]
    return EXTRA_COLOURS[extras.index(strategy) % len(EXTRA_COLOURS)]


def plot(name, strategies, runs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_d, ax_o, ax_p, ax_s) = plt.subplots(
        4, 1, sharex=True, figsize=(11, 11),
        gridspec_kw={"height_ratios": [3, 0.5 + 0.45 * len(strategies), 2.2,
                                       2.2 + 0.15 * len(strategies)]})
    first = runs[(name, strategies[0])]
    for i, strat in enumerate(strategies):
        run = runs[(name, strat)]
        col = colour(strat, strategies)
        ls = LINESTYLES.get(strat, "-")
        lw = 2.2 if strat == "smart" else 1.5
        ax_d.plot(run.times, run.distances, color=col, linestyle=ls, linewidth=lw, label=strat)
        ax_p.plot(run.times, [r["penetration"] for r in run.rows], color=col, linestyle=ls,
                  linewidth=lw)
        occ = intervals(run.times, [r["occluded"] == 1 for r in run.rows], run.dt)
        stuck = intervals(run.times, run.stuck, run.dt)
        ax_o.broken_barh(occ, (i - 0.4, 0.55), facecolors=col)
        ax_o.broken_barh(stuck, (i + 0.22, 0.18), facecolors="black")
        plot_seen(ax_s, run, i, col, ls, lw)
    if not any(r["occluded"] or f for s in strategies
               for r, f in zip(runs[(name, s)].rows, runs[(name, s)].stuck)):
        ax_o.text(0.5, 0.5, "never occluded, never stuck", transform=ax_o.transAxes,
                  ha="center", va="center", fontsize=9, color="0.4")
    # Mode changes (scripted, the same under every strategy).
    prev = first.rows[0]["mode"]
    for r in first.rows[1:]:
        if r["mode"] != prev:
            for ax in (ax_d, ax_o, ax_p, ax_s):
                ax.axvline(r["time"], color="0.55", linewidth=0.8, linestyle="--")
            ax_d.annotate(r["mode"].replace("_", " "), (r["time"], 0.97),
                          xycoords=("data", "axes fraction"), xytext=(2, 0),
                          textcoords="offset points", fontsize=8, color="0.35",
                          rotation=90, va="top", ha="left")
            prev = r["mode"]
    # The windows the claims measure in this script, shaded.
    for wname, (script, _, pred) in WINDOWS.items():
        if script != name:
            continue
        for t0, w in intervals(first.times, [pred(r) for r in first.rows], first.dt):
            for ax in (ax_d, ax_p):
                ax.axvspan(t0, t0 + w, color="#f3e6a0", alpha=0.6, zorder=0)
            ax_d.annotate(wname.replace("_", " "), (t0 + w / 2, 0.02),
                          xycoords=("data", "axes fraction"), ha="center", va="bottom",
                          fontsize=8, color="#7a6500")
    if any(r["mode"] == "isometric" for run in (runs[(name, s)] for s in strategies)
           for r in run.rows):
        ax_d.set_yscale("log")  # isometric is ~60 m away, third person ~8 m, first ~0.5 m
        ax_d.set_ylabel("camera–focus distance (m, log)")
    else:
        ax_d.set_ylabel("camera–focus distance (m)")
    ax_d.grid(True, alpha=0.3)
    fig.legend(*ax_d.get_legend_handles_labels(), loc="upper center", ncol=len(strategies),
               fontsize=9, frameon=False, bbox_to_anchor=(0.5, 0.955))
    ax_o.set_yticks(range(len(strategies)))
    ax_o.set_yticklabels(strategies, fontsize=9)
    ax_o.set_ylim(-0.6, len(strategies) - 0.4)
    ax_o.invert_yaxis()
    ax_o.set_ylabel("occluded (bar)\nstuck (black)", fontsize=9)
    ax_o.grid(True, axis="x", alpha=0.3)
    ax_p.set_yscale("symlog", linthresh=PENETRATING_DEPTH_M, linscale=0.6)
    ax_p.axhline(PENETRATING_DEPTH_M, color="red", linewidth=0.8, linestyle="--")
    ax_p.annotate("1 cm", (0, PENETRATING_DEPTH_M), xycoords=("axes fraction", "data"),
                  xytext=(3, 2), textcoords="offset points", fontsize=8, color="red")
    deepest = max(r["penetration"] for s in strategies for r in runs[(name, s)].rows)
    ax_p.set_ylim(0, max(0.2, deepest * 1.6))  # always show the 1 cm and 10 cm ticks
    ax_p.set_ylabel("penetration (m)\nlog above 1 cm", fontsize=9)
    ax_p.grid(True, alpha=0.3)
    ax_s.axhline(0.5, color="red", linewidth=0.8, linestyle="--")
    ax_s.set_ylim(-BAD_LANE * len(strategies) - 0.02, 1.05)
    ax_s.set_yticks([0, 0.25, 0.5, 0.75, 1])
    ax_s.set_ylabel("seen fraction\n(bars: bad shots)", fontsize=9)
    ax_s.set_xlabel("time (s)")
    ax_s.grid(True, alpha=0.3)
    ax_s.set_xlim(0, first.times[-1] + first.dt)
    fig.suptitle(f"{name} — {SITUATIONS.get(name, '')}", fontsize=12, y=0.985)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=100)
    plt.close(fig)
    os.replace(tmp, path)


BAD_LANE = 0.07  # height of each strategy's bad-shot lane below the seen-fraction plot


def plot_seen(ax, run, lane, col, ls, lw):
    """The run's seen fraction (first person, not judged, left blank) and its bad-shot frames as
    bars in its own lane below 0."""
    seen = [r["seen_fraction"] if r["mode"] != "first_person" else float("nan")
            for r in run.rows]
    ax.plot(run.times, seen, color=col, linestyle=ls, linewidth=lw)
    bad = intervals(run.times, [r["mode"] != "first_person" and r["bad_shot"] == 1
                                for r in run.rows], run.dt)
    ax.broken_barh(bad, (-BAD_LANE * (lane + 1), 0.8 * BAD_LANE), facecolors=col)


_PLOT_RUNS = {}


def plot_worker(name, strategies, path):
    plot(name, strategies, _PLOT_RUNS, path)


# ---------------------------------------------------------------------------------------
# Markdown and HTML


def table_rows(names, strategies, runs):
    """[(name, strategy, [cell texts], [cell failed a goal?], goal text, passed, shot-goal
    text, shot goal passed)]: METRIC_COLUMNS then SHOT_COLUMNS."""
    out = []
    for name in names:
        for strat in strategies:
            run = runs[(name, strat)]
            crit = run.goal_criteria()
            cells, bad = [], []
            for _, key, fmt in METRIC_COLUMNS:
                cells.append(fmt.format(run.metric(key)))
                bad.append({"longest_occluded_s": not crit["occlusion"],
                            "penetrating_frames": not crit["penetration"],
                            "stuck_time_s": not crit["stuck"],
                            "distance_reversals_per_s": not crit["reversals"]}.get(key, False))
            passed, failed = run.goal()
            shot_crit = run.shot_criteria()
            for _, key, fmt, criterion in SHOT_COLUMNS:
                cells.append(fmt.format(run.metric(key)))
                bad.append(criterion is not None and not shot_crit[criterion])
            shot_passed, shot_failed = run.shot_goal()
            out.append((name, strat, cells, bad, "pass" if passed else
                        "fail: " + ", ".join(failed), passed,
                        "pass" if shot_passed else "fail: " + ", ".join(shot_failed),
                        shot_passed))
    return out


def tour_vs_ray(strategies, runs):
    """Per strategy: the tour's metrics worse than under ray (issue 6's tour criterion)."""
    if ("tour", "ray") not in runs:
        return []
    ray = runs[("tour", "ray")]
    keys = [("longest_occluded_s", "longest occluded", "{:.2f} s"),
            ("occluded_fraction", "occluded fraction", "{:.3f}"),
            ("penetrating_frames", "penetrating frames", "{:d}"),
            ("max_penetration_m", "max penetration", "{:.3f} m"),
            ("stuck_time_s", "stuck", "{:.2f} s"),
            ("distance_reversals_per_s", "reversals", "{:.2f}/s"),
            ("max_jerk_m_s3", "max jerk", "{:.0f} m/s³")]
    out = []
    for strat in strategies:
        if strat == "ray" or ("tour", strat) not in runs:
            continue
        run = runs[("tour", strat)]
        worse = [f"{label} {fmt.format(run.metric(k))} (ray {fmt.format(ray.metric(k))})"
                 for k, label, fmt in keys if run.metric(k) > ray.metric(k) + 1e-9]
        out.append((strat, worse))
    return out


def goal_text():
    return (f"Goal (issue 6): longest occluded stretch <= {GOAL_LONGEST_OCCLUDED_S:g} s, no "
            "frame penetrating more than 1 cm, never stuck (stuck: more than "
            f"{STUCK_DISTANCE_M:g} m from the desired position while slower than "
            f"{STUCK_SPEED_M_S:g} m/s for at least {STUCK_STRETCH_S:g} s), at most "
            f"{GOAL_REVERSALS_PER_S:g} camera–player "
            f"distance reversal per second (swings of at least {REVERSAL_AMPLITUDE_M * 100:g} "
            "cm), and the tour's metrics no worse than ray.")


def shot_goal_text():
    return (f"Shot goal (gamecam's shot judgement, README): bad shots at most "
            f"{100 * GOAL_BAD_SHOT_FRACTION:g} % of the judged frames (third person and "
            f"isometric), longest bad-shot stretch <= {GOAL_LONGEST_BAD_SHOT_S:g} s, no cut "
            "(camera acceleration above 5,000 m/s² outside first person), no frame penetrating "
            "more than 1 cm, never stuck.")


def table_header():
    return (["situation", "strategy"] + [h for h, _, _ in METRIC_COLUMNS]
            + [h for h, _, _, _ in SHOT_COLUMNS] + ["goal", "shot goal"])


def write_markdown(path, ctx):
    names, strategies, runs, claims = ctx["names"], ctx["strategies"], ctx["runs"], ctx["claims"]
    L = ["# The thesis's hard situations, measured", "",
         f"Generated by `{ctx['command']}` with `{ctx['gamecam']}`{ctx['commit']}: every "
         f"script headless (`gamecam play SCRIPT --no-render --avoidance S`) under "
         f"{', '.join(f'`{s}`' for s in strategies)}. Plots: [report.html](report.html).", "",
         "## Metrics and goal check", "", goal_text(), "", shot_goal_text(), ""]
    header = table_header()
    L.append("| " + " | ".join(header) + " |")
    L.append("|" + "|".join(["---", "---"] + ["---:"] * (len(METRIC_COLUMNS) + len(SHOT_COLUMNS))
                            + ["---", "---"]) + "|")
    for name, strat, cells, bad, goal, passed, shot, shot_passed in table_rows(
            names, strategies, runs):
        cells = [f"**{c}**" if b else c for c, b in zip(cells, bad)]
        L.append("| " + " | ".join([name, strat] + cells + [goal, shot]) + " |")
    L += ["", "Bold: the figure misses the goal or the shot goal.", ""]
    for title, passes in (("Goal passed, per script", lambda r: r.goal()[0]),
                          ("Shot goal passed, per script", lambda r: r.shot_goal()[0])):
        L += [f"### {title}", ""]
        L.append("| situation | " + " | ".join(strategies) + " |")
        L.append("|---|" + "|".join([":---:"] * len(strategies)) + "|")
        for name in names:
            L.append(f"| {name} | " + " | ".join(
                "pass" if passes(runs[(name, s)]) else "fail" for s in strategies) + " |")
        L.append("| **passed** | " + " | ".join(
            f"{sum(passes(runs[(n, s)]) for n in names)} / {len(names)}" for s in strategies)
            + " |")
        L.append("")
    tvr = tour_vs_ray(strategies, runs)
    if tvr:
        L += ["", "### The tour against ray", ""]
        for strat, worse in tvr:
            L.append(f"- `{strat}`: " + ("no metric worse than ray" if not worse else
                                          "worse than ray in " + "; ".join(worse)))
    if ctx.get("random") is not None:
        L += [""] + random_sets.markdown(ctx["random"], ctx.get("random_sheet_note"))
    elif ctx.get("random_skipped"):
        L += ["", "## Random play", "", ctx["random_skipped"]]
    L += ["", "## The thesis's claims, measured", "",
          "Each verdict is computed from the metrics above by the stated rule; "
          "\"not measured\" when the needed runs were not selected.", ""]
    for i, c in enumerate(claims, 1):
        L.append(f"{i}. **{c.text}** ({c.ref}) — **{c.verdict}**"
                 + (f": {c.why}." if c.why else "."))
        L.append(f"    - Rule: {c.rule}.")
        for e in c.evidence:
            L.append(f"    - {e}.")
        if c.figures:
            L.append("    - Figures: " + ", ".join(f"[{f}]({f}.png)" for f in c.figures) + ".")
    L += ["", "## Plots", ""]
    for name in names:
        L.append(f"- [{name}]({name}.png): {SITUATIONS.get(name, '')}")
    if ctx.get("sheets") is not None:
        L += ["", "## Contact sheets", "",
              "The worst shot of each of the longest bad-shot stretches per script and strategy, "
              f"beside the same moment under `{contact_sheets.DEFAULT_STRATEGY}`: "
              "[report.html](report.html)."]
    L.append("")
    atomic_write(path, "\n".join(L))


CSS = """
body { font-family: sans-serif; margin: 2em; max-width: 1200px; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 3px 7px; }
th { background: #eee; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.bad { background: #fbe3e3; color: #a00; font-weight: bold; }
td.pass { background: #e3f5e3; color: #060; }
td.fail { background: #fbe3e3; color: #a00; }
tr.first td { border-top: 2px solid #888; }
.agrees { color: #060; font-weight: bold; }
.disagrees { color: #a00; font-weight: bold; }
.partly { color: #a60; font-weight: bold; }
.notmeasured { color: #777; font-weight: bold; }
img { max-width: 100%; border: 1px solid #ddd; }
.sheet { display: flex; flex-wrap: wrap; gap: 10px; }
figure.shot { margin: 0; padding: 4px; border: 1px solid #ccc; background: #fafafa; }
figure.shot .pair { display: flex; gap: 3px; }
figure.shot img { max-width: none; }
figure.shot figcaption { font-size: 0.8em; margin-top: 3px; max-width: 646px; }
p.nobad { color: #060; }
li { margin-bottom: 0.4em; }
"""


def write_html(path, ctx):
    names, strategies, runs, claims = ctx["names"], ctx["strategies"], ctx["runs"], ctx["claims"]
    e = html.escape
    H = ["<!DOCTYPE html>", "<html><head><meta charset='utf-8'>",
         "<title>gamecam: the thesis's hard situations, measured</title>",
         f"<style>{CSS}</style></head><body>",
         "<h1>The thesis's hard situations, measured</h1>",
         f"<p>Generated by <code>{e(ctx['command'])}</code> with <code>{e(ctx['gamecam'])}"
         f"</code>{e(ctx['commit'])}: every script headless under "
         f"{', '.join('<code>' + e(s) + '</code>' for s in strategies)}. Markdown: "
         "<a href='report.md'>report.md</a>.</p>",
         "<h2>Metrics and goal check</h2>", f"<p>{e(goal_text())}</p>",
         f"<p>{e(shot_goal_text())}</p>", "<table>",
         "<tr>" + "".join(f"<th>{e(h)}</th>" for h in table_header()) + "</tr>"]
    for name, strat, cells, bad, goal, passed, shot, shot_passed in table_rows(
            names, strategies, runs):
        first = strat == strategies[0]
        H.append(f"<tr{' class=first' if first else ''}><td><a href='#{e(name)}'>{e(name)}"
                 f"</a></td><td>{e(strat)}</td>"
                 + "".join(f"<td class='num{' bad' if b else ''}'>{e(c)}</td>"
                           for c, b in zip(cells, bad))
                 + f"<td class='{'pass' if passed else 'fail'}'>{e(goal)}</td>"
                 + f"<td class='{'pass' if shot_passed else 'fail'}'>{e(shot)}</td></tr>")
    H.append("</table>")
    for title, passes in (("Goal passed, per script", lambda r: r.goal()[0]),
                          ("Shot goal passed, per script", lambda r: r.shot_goal()[0])):
        H += [f"<h3>{e(title)}</h3>", "<table><tr><th>situation</th>"
              + "".join(f"<th>{e(s)}</th>" for s in strategies) + "</tr>"]
        for name in names:
            H.append(f"<tr><td>{e(name)}</td>" + "".join(
                "<td class='pass'>pass</td>" if passes(runs[(name, s)]) else
                "<td class='fail'>fail</td>" for s in strategies) + "</tr>")
        H.append("<tr><th>passed</th>" + "".join(
            f"<th>{sum(passes(runs[(n, s)]) for n in names)} / {len(names)}</th>"
            for s in strategies) + "</tr></table>")
    tvr = tour_vs_ray(strategies, runs)
    if tvr:
        H.append("<h3>The tour against ray</h3><ul>")
        for strat, worse in tvr:
            H.append(f"<li><code>{e(strat)}</code>: " + (
                "no metric worse than ray" if not worse else
                "worse than ray in " + e("; ".join(worse))) + "</li>")
        H.append("</ul>")
    if ctx.get("random") is not None:
        H += random_sets.html_section(ctx["random"], ctx.get("random_sheet"))
    elif ctx.get("random_skipped"):
        H += ["<h2 id='random-play'>Random play</h2>", f"<p>{e(ctx['random_skipped'])}</p>"]
    H += ["<h2>The thesis's claims, measured</h2>",
          "<p>Each verdict is computed from the metrics above by the stated rule; "
          "&ldquo;not measured&rdquo; when the needed runs were not selected.</p>", "<ol>"]
    for c in claims:
        cls = c.verdict.replace(" ", "")
        H.append(f"<li><b>{e(c.text)}</b> ({e(c.ref)}) — <span class='{cls}'>{e(c.verdict)}"
                 f"</span>{(': ' + e(c.why)) if c.why else ''}.<ul>"
                 f"<li>Rule: {e(c.rule)}.</li>"
                 + "".join(f"<li>{e(x)}.</li>" for x in c.evidence)
                 + ("<li>Figures: " + ", ".join(f"<a href='#{e(f)}'>{e(f)}</a>"
                                                for f in c.figures) + ".</li>"
                    if c.figures else "") + "</ul></li>")
    sheets = ctx.get("sheets")
    H += ["</ol>", "<h2>Plots" + (" and contact sheets" if sheets is not None else "") + "</h2>",
          "<p>Per script: camera–focus distance, occluded (bars) and stuck (black) frames, "
          "the penetration depth (log scale above 1 cm) and the seen fraction of the player "
          "(17 samples; bars below it: bad-shot frames), one line per strategy. Dashed "
          "verticals: camera mode changes.</p>"]
    if sheets is not None:
        H.append("<p>Contact sheets: per strategy the worst frame of each of its "
                 f"{contact_sheets.SHOTS_PER_SHEET} longest bad-shot stretches (then by lowest "
                 "seen fraction), rendered with <code>gamecam play --shots-at ... --overlay "
                 "</code> (the HUD's last line gives the judgement), beside the same moment "
                 f"under <code>{contact_sheets.DEFAULT_STRATEGY}</code>.</p>")
    for name in names:
        H.append(f"<h3 id='{e(name)}'>{e(name)}: {e(SITUATIONS.get(name, ''))}</h3>"
                 f"<p><a href='{e(name)}.png'><img src='{e(name)}.png' "
                 f"alt='{e(name)} plot'></a></p>")
        if sheets is not None:
            H += [sheets[(name, s)] for s in strategies]
    H.append("</body></html>")
    atomic_write(path, "\n".join(H) + "\n")


def atomic_write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def git_commit():
    try:
        head = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, timeout=10)
        if head.returncode != 0:
            return ""
        dirty = subprocess.run(["git", "-C", REPO, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return f" at commit {head.stdout.strip()}" + (" (with uncommitted changes)" if dirty else "")
    except OSError:
        return ""


# ---------------------------------------------------------------------------------------


def script_name(path):
    return os.path.splitext(os.path.basename(path))[0]


def default_scripts():
    situations = os.path.join(REPO, "scripts", "situations")
    out = sorted(os.path.join(situations, f) for f in os.listdir(situations)
                 if f.endswith(".yaml")) if os.path.isdir(situations) else []
    tour = os.path.join(REPO, "scripts", "tour.yaml")
    if os.path.isfile(tour):
        out.append(tour)
    return out


def make_sheets(gamecam, scripts, names, strategies, runs, out, jobs):
    """Renders every contact sheet's moments (contact_sheets.plan) and returns
    {(script, strategy): the sheet's HTML}. Each rendering run must be the measured run: its
    state hash is checked against the run's summary.json."""
    todo = contact_sheets.plan(names, strategies, runs)
    tasks = {}
    for (name, strat), frames in todo.items():
        fps = contact_sheets.frame_rate(runs[(name, strategies[0])].dt)
        size = contact_sheets.sheet_size(scripts[name])
        tasks[(name, strat)] = (scripts[name], strat, frames, fps, size,
                                contact_sheets.sheet_dir(out, name, strat))
    rendered, failures = contact_sheets.render_all(gamecam, jobs, tasks)
    if failures:
        raise ReportError(f"{len(failures)} contact-sheet renderings failed (--no-sheets skips "
                          "them):\n  " + "\n  ".join(sorted(failures)))
    default_rows = {}
    for (name, strat), d in rendered.items():
        with open(os.path.join(d, "summary.json")) as f:
            got = json.load(f)["state_hash"]
        if (name, strat) in runs and got != runs[(name, strat)].summary["state_hash"]:
            raise ReportError(f"{name} / {strat}: the contact sheet's run ({d}) has state hash "
                              f"{got}, the measured run {runs[(name, strat)].summary['state_hash']}"
                              ": the pictures would not show the measured moments")
        telemetry = os.path.join(d, "telemetry.csv")
        if strat == contact_sheets.DEFAULT_STRATEGY:
            default_rows[name] = read_telemetry(telemetry)
        os.remove(telemetry)  # the same as the measured run's (or, for smart alone, read)
    sizes = {n: contact_sheets.sheet_size(scripts[n]) for n in names}
    return {(n, s): contact_sheets.sheet_html(out, n, s, runs[(n, s)], default_rows.get(n),
                                              sizes[n])
            for n in names for s in strategies}


def main(argv):
    ap = argparse.ArgumentParser(
        prog="scripts/report", description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Exit codes: 0 written, 2 gamecam missing, a run failed or bad arguments.")
    ap.add_argument("--gamecam", help="the gamecam executable (default: build/game/demo/"
                    "gamecam, then PATH)")
    ap.add_argument("--strategies", help="comma-separated avoidance strategies (default: "
                    "every name `gamecam play --help` lists for --avoidance)")
    ap.add_argument("--scripts", nargs="+", metavar="SCRIPT",
                    help="playthrough scripts (default: scripts/situations/*.yaml and "
                    "scripts/tour.yaml)")
    ap.add_argument("--out", default=os.path.join("out", "report"),
                    help="output folder (default out/report)")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (default 2)")
    ap.add_argument("--no-sheets", action="store_true",
                    help="no contact sheets (they render the worst shots with gamecam, which "
                    "needs a GL context; the rest of the report does not)")
    ap.add_argument("--no-random", action="store_true",
                    help="no random-play sets (the CI set: level seeds "
                    f"{random_sets.CI_SEEDS} and the tour; the validation set)")
    ap.add_argument("--validation-seeds", default=random_sets.VALIDATION_SEEDS, metavar="A-B",
                    help="level seeds of the validation set (default "
                    f"{random_sets.VALIDATION_SEEDS}; play seed "
                    f"{random_sets.VALIDATION_PLAY_SEED}); A-B, a,b,c or a mix")
    # For the tests: a smaller CI set and shorter scripts (the report then shows them).
    ap.add_argument("--random-ci-seeds", default=random_sets.CI_SEEDS, help=argparse.SUPPRESS)
    ap.add_argument("--random-minutes", type=float, default=None, help=argparse.SUPPRESS)
    ap.add_argument("-q", "--quiet", action="store_true", help="no progress lines")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        raise ReportError("--jobs must be at least 1")
    try:
        random_sets.check_seed_list(args.validation_seeds, "--validation-seeds")
        random_sets.check_seed_list(args.random_ci_seeds, "--random-ci-seeds")
    except random_sets.RandomSetError as err:
        raise ReportError(str(err))
    if args.random_minutes is not None and not 0 < args.random_minutes <= 60:
        raise ReportError("--random-minutes: give minutes in (0, 60]")

    import importlib.util
    if importlib.util.find_spec("matplotlib") is None:
        raise ReportError(f"{sys.executable} has no matplotlib: run scripts/install-deps "
                          "(python3-matplotlib) and use Debian's /usr/bin/python3")

    gamecam = find_gamecam(args.gamecam)
    scripts = [os.path.abspath(s) for s in (args.scripts or default_scripts())]
    if not scripts:
        raise ReportError("no scripts: pass --scripts FILE... (none in scripts/situations/)")
    for s in scripts:
        if not os.path.isfile(s):
            raise ReportError(f"--scripts: {s} does not exist")
    names = [script_name(s) for s in scripts]
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise ReportError(f"--scripts: two scripts named {', '.join(dupes)}; names must be "
                          "unique (they name the plots and table rows)")

    accepted, listed = detect_strategies(gamecam, scripts[0])
    if args.strategies:
        strategies = [s.strip() for s in args.strategies.split(",") if s.strip()]
        if not strategies:
            raise ReportError("--strategies: empty list")
        if len(set(strategies)) != len(strategies):
            raise ReportError(f"--strategies {args.strategies}: a name appears twice")
        unknown = [s for s in strategies if s not in accepted]
        if unknown and listed:
            raise ReportError(f"--strategies: gamecam does not accept {', '.join(unknown)} "
                              f"(its --avoidance takes {'|'.join(accepted)})")
    else:
        strategies = accepted

    out = os.path.abspath(args.out)
    os.makedirs(os.path.join(out, "runs"), exist_ok=True)
    jobs = [(s, n, strat, os.path.join(out, "runs", n, strat))
            for s, n in zip(scripts, names) for strat in strategies]
    if not args.quiet:
        print(f"report: {len(jobs)} runs ({len(scripts)} scripts x {len(strategies)} "
              f"strategies: {', '.join(strategies)}), {args.jobs} at a time, into {out}")
    failures = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(run_one, gamecam, s, strat, d): (n, strat)
                   for s, n, strat, d in jobs}
        for fut in concurrent.futures.as_completed(futures):
            n, strat = futures[fut]
            try:
                cmd, proc = fut.result()
            except OSError as e:
                failures.append(f"{n} / {strat}: cannot run {gamecam}: {e}")
                continue
            if proc.returncode != 0:
                msg = (proc.stderr.strip() or proc.stdout.strip() or "(no output)")
                failures.append(f"{n} / {strat}: exit {proc.returncode}: "
                                f"{' '.join(cmd)}\n    {msg}")
            elif not args.quiet:
                print(f"report: {n} / {strat} done", flush=True)
    if failures:
        raise ReportError(f"{len(failures)} of {len(jobs)} runs failed:\n  "
                          + "\n  ".join(sorted(failures)))

    runs = {}
    for _, n, strat, d in jobs:
        try:
            runs[(n, strat)] = Run(n, strat, d)
        except (OSError, ValueError, KeyError) as e:
            raise ReportError(f"{n} / {strat}: cannot read the results in {d}: {e}")

    random = None
    if not args.no_random:
        random = random_sets.make_sets(out, args.random_ci_seeds, args.validation_seeds)
        log = (lambda msg: None) if args.quiet else (lambda msg: print(msg, flush=True))
        try:
            random_sets.run_sets(gamecam, random, strategies, args.jobs, args.random_minutes,
                                 REPO, log)
        except random_sets.RandomSetError as err:
            raise ReportError(str(err))

    sheets = None
    if not args.no_sheets:
        started = time.monotonic()
        sheets = make_sheets(gamecam, dict(zip(names, scripts)), names, strategies, runs, out,
                             args.jobs)
        if not args.quiet:
            print(f"report: contact sheets rendered in {time.monotonic() - started:.1f} s",
                  flush=True)
    random_sheet = random_sheet_note = None
    if random is not None and not args.no_sheets:
        started = time.monotonic()
        try:
            random_sheet, random_sheet_note = random_sets.make_sheet(
                gamecam, random[0], strategies, out, args.jobs)
        except (random_sets.RandomSetError, OSError, KeyError, ValueError) as err:
            raise ReportError(f"random-play contact sheet: {err}")
        if not args.quiet:
            print(f"report: random-play contact sheet rendered in "
                  f"{time.monotonic() - started:.1f} s", flush=True)
    claims = evaluate_claims(runs, names, strategies)
    # Plots in worker processes too (matplotlib is the slow part); forked, they share `runs`.
    global _PLOT_RUNS
    _PLOT_RUNS = runs
    import multiprocessing
    with concurrent.futures.ProcessPoolExecutor(
            max_workers=args.jobs, mp_context=multiprocessing.get_context("fork")) as pool:
        for fut in [pool.submit(plot_worker, n, strategies, os.path.join(out, f"{n}.png"))
                    for n in names]:
            fut.result()
    shown = [a.replace(REPO + os.sep, "") for a in argv]  # repository paths, relative
    command = " ".join(["scripts/report"] + shown)
    ctx = {"names": names, "strategies": strategies, "runs": runs, "claims": claims,
           "command": command, "gamecam": os.path.relpath(gamecam, REPO)
           if gamecam.startswith(REPO + os.sep) else gamecam, "commit": git_commit(),
           "sheets": sheets, "random": random, "random_sheet": random_sheet,
           "random_sheet_note": random_sheet_note,
           "random_skipped": "Not run (--no-random)." if random is None else None}
    write_markdown(os.path.join(out, "report.md"), ctx)
    write_html(os.path.join(out, "report.html"), ctx)
    if not args.quiet:
        print(f"report: wrote {os.path.join(out, 'report.md')}, report.html and "
              f"{len(names)} plots")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except ReportError as err:
        print(f"report: error: {err}", file=sys.stderr)
        sys.exit(2)
