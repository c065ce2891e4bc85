"""The random-play sets (issue 13), for scripts/report.py.

Two sets of `gamecam random` (generated levels played with random scripts, headless):

- the CI set: level seeds 1-20 and the tour's level (--tour), play seed 1, 2 minutes, the set
  CTest asserts (RandomCiSet.*, label `random`);
- the validation set: level seeds 101-150 (--validation-seeds), play seed 2, 2 minutes, no
  tour. Its figures are measured and reported, never tuned against.

Per set (CI generated levels, CI tour level, validation) and strategy the figures are pooled
from the runs of OUT/random/<set>/random_summary.json (bad shots: the sum of bad_shot_frames
over the sum of judged_frames, so a run with few judged frames counts for few) and checked
against issue 13's goals for unscripted play: bad shots at most 2 %, no cut, no frame
penetrating more than 1 cm, no non-finite value, fewer bad shots than `ray`.

Contact sheets: the CONTACT_STRATEGY runs of the CI set, the SHOTS_PER_SHEET longest bad-shot
stretches across the whole set (contact_sheets.worst_shots per run, then the same order across
the runs), each rendered with `gamecam play OUT/random/ci/scripts/<seed>.yaml --shots-at ...
--overlay` beside the same moment under COMPANION_STRATEGY.
"""

import csv
import html
import json
import math
import os
import re
import subprocess
import time

import contact_sheets

GOAL_BAD_SHOT_FRACTION = 0.02  # bad shots at most 2 % of the judged frames, pooled over a set
GOAL_CUTS = 0                  # no cut
GOAL_PENETRATING_FRAMES = 0    # no frame deeper than 1 cm
GOAL_NON_FINITE = 0            # no non-finite value
BASELINE = "ray"               # the thesis's best: the strategies must have fewer bad shots

CI_SEEDS = "1-20"
CI_PLAY_SEED = 1
VALIDATION_SEEDS = "101-150"
VALIDATION_PLAY_SEED = 2

CONTACT_STRATEGY = contact_sheets.DEFAULT_STRATEGY  # smart
COMPANION_STRATEGY = BASELINE

SEED_LIST = re.compile(r"^\d+(-\d+)?(,\d+(-\d+)?)*$")


class RandomSetError(Exception):
    """A random set that could not be run or read: the message says which and why."""


class RandomSet:
    """One `gamecam random` invocation: its folder and what it ran."""

    def __init__(self, key, title, seeds, play_seed, tour, root):
        self.key, self.title, self.seeds, self.play_seed = key, title, seeds, play_seed
        self.tour, self.root = tour, root  # root: the report's folder
        self.out = os.path.join(root, "random", key)
        self.summary = None  # random_summary.json, once run
        self.seconds = None  # wall clock of the run
        self.args = []       # gamecam random's arguments as run, --out relative to root

    def arguments(self, strategies, jobs, minutes, out):
        args = ["--level-seeds", self.seeds, "--play-seed", str(self.play_seed)]
        if self.tour:
            args.append("--tour")
        if minutes is not None:
            args += ["--minutes", f"{minutes:g}"]
        return args + ["--avoidance", ",".join(strategies), "--jobs", str(jobs), "--out", out,
                       "-q"]

    def command(self, gamecam, strategies, jobs, minutes):
        self.args = self.arguments(strategies, jobs, minutes,
                                   os.path.relpath(self.out, self.root))
        return [gamecam, "random"] + self.arguments(strategies, jobs, minutes, self.out)


def make_sets(out, ci_seeds=CI_SEEDS, validation_seeds=VALIDATION_SEEDS):
    return [RandomSet("ci", "CI set", ci_seeds, CI_PLAY_SEED, True, out),
            RandomSet("validation", "validation set", validation_seeds, VALIDATION_PLAY_SEED,
                      False, out)]


def check_seed_list(text, option):
    if not SEED_LIST.match(text):
        raise RandomSetError(f"{option} {text}: give seeds like 101-150, 3,7,9 or 1-5,9")
    for part in text.split(","):
        a, _, b = part.partition("-")
        if b and int(b) < int(a):
            raise RandomSetError(f"{option} {text}: the range '{part}' runs backwards")


def run_sets(gamecam, sets, strategies, jobs, minutes, cwd, log):
    """Runs every set one after the other (each with --jobs `jobs`) and reads its summary."""
    for s in sets:
        cmd = s.command(gamecam, strategies, jobs, minutes)
        started = time.monotonic()
        try:
            # In the repository, so that --tour finds this checkout's scripts/tour.yaml.
            proc = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
        except OSError as e:
            raise RandomSetError(f"{s.title}: cannot run {gamecam}: {e}")
        s.seconds = time.monotonic() - started
        if proc.returncode != 0:
            msg = proc.stderr.strip() or proc.stdout.strip() or "(no output)"
            raise RandomSetError(f"{s.title}: exit {proc.returncode}: {' '.join(cmd)}\n    {msg}")
        path = os.path.join(s.out, "random_summary.json")
        try:
            with open(path) as f:
                s.summary = json.load(f)
        except (OSError, ValueError) as e:
            raise RandomSetError(f"{s.title}: cannot read {path}: {e}")
        if not s.summary.get("runs"):
            raise RandomSetError(f"{s.title}: {path} lists no runs")
        log(f"report: {s.title} ({len(s.summary['runs'])} runs) played in {s.seconds:.1f} s")


# ---------------------------------------------------------------------------------------
# Figures per set and strategy


def value(run, key):
    """A run's figure; random_summary.json writes a non-finite one as null: NaN here."""
    v = run.get(key)
    return float("nan") if v is None else v


class Figures:
    """The pooled figures of one strategy over a group of runs."""

    KEYS = ("judged_frames", "bad_shot_frames", "bad_shot_fraction", "longest_bad_shot_s",
            "cuts", "penetrating_frames", "max_penetration_m", "stuck_time_s",
            "distance_reversals_per_s", "judged_reversals_per_s", "non_finite_values")

    def __init__(self, runs):
        self.runs = runs
        v = lambda k: [value(r, k) for r in runs]  # noqa: E731
        self.count = len(runs)
        self.judged = sum(v("judged_frames"))
        self.bad = sum(v("bad_shot_frames"))
        self.bad_fraction = self.bad / self.judged if self.judged > 0 else 0.0
        worst = max(runs, key=lambda r: (nan_high(value(r, "bad_shot_fraction")),))
        self.worst_fraction = value(worst, "bad_shot_fraction")
        self.worst_level = worst["level"]
        self.longest_bad = max(v("longest_bad_shot_s"), key=nan_high)
        self.cuts = sum(v("cuts"))
        self.penetrating = sum(v("penetrating_frames"))
        self.max_penetration = max(v("max_penetration_m"), key=nan_high)
        self.stuck = max(v("stuck_time_s"), key=nan_high)
        rev = v("distance_reversals_per_s")
        self.reversals_mean = sum(rev) / len(rev)
        self.reversals_max = max(rev, key=nan_high)
        judged_rev = v("judged_reversals_per_s")
        self.judged_reversals_mean = sum(judged_rev) / len(judged_rev)
        self.judged_reversals_max = max(judged_rev, key=nan_high)
        self.non_finite = sum(v("non_finite_values"))
        # A figure gamecam could not write as a number counts as non-finite too.
        self.null_figures = sum(1 for r in runs for k, x in r.items()
                                if k not in TEXT_FIELDS and x is None)


# The fields of a run record in random_summary.json that are not figures (the tour's seed is
# null).
TEXT_FIELDS = ("level", "seed", "strategy", "spawn", "script", "out", "state_hash")


def nan_high(x):
    """Sort key: NaN above everything (the worst)."""
    return math.inf if math.isnan(x) else x


def groups(rset):
    """[(group title, {strategy: [run records]})] of a set: the generated levels, and the
    tour's level when the set has it."""
    strategies = rset.summary["strategies"]
    generated = {s: [r for r in rset.summary["runs"] if r["seed"] is not None
                     and r["strategy"] == s] for s in strategies}
    tour = {s: [r for r in rset.summary["runs"] if r["seed"] is None and r["strategy"] == s]
            for s in strategies}
    out = []
    if any(generated.values()):
        out.append((f"{rset.title}, generated levels", generated))
    if any(tour.values()):
        out.append((f"{rset.title}, tour level", tour))
    return out


class Row:
    """One table row: a group of one set under one strategy, and its goal check."""

    def __init__(self, group, strategy, figures, baseline):
        self.group, self.strategy, self.f = group, strategy, figures
        f = figures
        self.baseline = baseline  # the BASELINE's Figures in the same group, or None
        finite = f.non_finite <= GOAL_NON_FINITE and f.null_figures == 0
        self.criteria = {
            "bad shots": f.bad_fraction <= GOAL_BAD_SHOT_FRACTION + 1e-12,
            "cuts": f.cuts <= GOAL_CUTS,
            "penetration": f.penetrating <= GOAL_PENETRATING_FRAMES,
            "finite": finite,
        }
        if strategy != BASELINE and baseline is not None:
            self.criteria[f"better than {BASELINE}"] = f.bad_fraction < baseline.bad_fraction
        texts = {"bad shots": f"{pct(f.bad_fraction)} % bad shots",
                 "cuts": f"{f.cuts:.0f} cuts",
                 "penetration": f"{f.penetrating:.0f} frames > 1 cm",
                 "finite": ", ".join(
                     ([f"{f.non_finite:.0f} non-finite values"] if f.non_finite else [])
                     + ([f"{f.null_figures} figures not finite"] if f.null_figures else [])),
                 f"better than {BASELINE}": f"not fewer bad shots than {BASELINE}"}
        self.failed = [texts[k] for k, ok in self.criteria.items() if not ok]
        self.passed = not self.failed

    def cells(self):
        """[(text, failed a goal?)] in COLUMNS' order."""
        f, c = self.f, self.criteria
        if self.strategy == BASELINE:
            vs = "—"
        elif self.baseline is None:
            vs = f"not measured ({BASELINE} not run)"
        else:
            vs = ("yes" if c[f"better than {BASELINE}"] else "no") + \
                f" ({BASELINE} {pct(self.baseline.bad_fraction)} %)"
        cells = [(f"{f.count}", False), (f"{f.judged:.0f}", False),
                (f"{pct(f.bad_fraction)}", not c["bad shots"]),
                (f"{pct(f.worst_fraction)} ({f.worst_level})", False),
                (f"{f.longest_bad:.2f}", False),
                (f"{f.cuts:.0f}", not c["cuts"]),
                (f"{f.penetrating:.0f}", not c["penetration"]),
                (f"{f.max_penetration:.3f}", False),
                (f"{f.stuck:.2f}", False),
                (f"{f.reversals_mean:.2f}", False), (f"{f.reversals_max:.2f}", False),
                (f"{f.judged_reversals_mean:.2f}", False),
                (f"{f.judged_reversals_max:.2f}", False),
                (f"{f.non_finite:.0f}", not c["finite"]),
                (vs, c.get(f"better than {BASELINE}", True) is False)]
        return [(t, bad or "nan" in t) for t, bad in cells]  # a figure that is not finite


COLUMNS = ["runs", "judged frames", "bad shots (%)", "worst run's bad shots (%, level)",
           "longest bad stretch (s)", "cuts", "penetrating frames (> 1 cm)",
           "max penetration (m)", "stuck, max (s)", "reversals/s, mean", "reversals/s, max",
           "judged reversals/s, mean", "judged reversals/s, max", "non-finite values",
           f"fewer bad shots than {BASELINE}"]


def pct(fraction):
    return f"{100 * fraction:.2f}"


def rows(sets):
    out = []
    for rset in sets:
        for group, by_strategy in groups(rset):
            figs = {s: Figures(r) for s, r in by_strategy.items() if r}
            for s, f in figs.items():
                out.append(Row(group, s, f, figs.get(BASELINE)))
    return out


def goal_text():
    return (f"Goals for random play (issue 13), per set and strategy over its runs: bad shots at "
            f"most {100 * GOAL_BAD_SHOT_FRACTION:g} % of the judged frames (pooled: the sum of "
            "the runs' bad-shot frames over the sum of their judged frames), no cut, no frame "
            "penetrating more than 1 cm, no non-finite value, and fewer bad shots than "
            f"`{BASELINE}` (the thesis's best).")


def set_text(rset):
    s = rset.summary
    seeds = s["level_seeds"]
    return (f"{rset.title}: level seeds {compress(seeds)} ({len(seeds)} levels"
            + (" and the tour's level" if s["tour"] else "")
            + f"), play seed {s['play_seed']}, {s['minutes']:g} min each, "
            + f"{len(s['runs'])} runs played in {rset.seconds:.1f} s, "
            + f"`gamecam random {' '.join(rset.args)}` (folders relative to the report's)")


def compress(seeds):
    """[1, 2, 3, 7] -> '1-3, 7'."""
    parts, i = [], 0
    while i < len(seeds):
        j = i
        while j + 1 < len(seeds) and seeds[j + 1] == seeds[j] + 1:
            j += 1
        parts.append(str(seeds[i]) if i == j else f"{seeds[i]}-{seeds[j]}")
        i = j + 1
    return ", ".join(parts)


INTRO = ("Generated levels played with random scripts (`gamecam random`, headless), under every "
         "strategy. The CI set is the one CTest asserts (`RandomCiSet.*`, label `random`). The "
         "validation set plays other levels with another play seed; its figures are measured "
         "and reported, never tuned against: no setting of the camera is chosen by them.")


def markdown(sets, sheet_note):
    L = ["## Random play", "", INTRO, ""]
    for rset in sets:
        L.append(f"- {set_text(rset)}")
    L += ["", goal_text(), ""]
    L.append("| set | strategy | " + " | ".join(COLUMNS) + " | goal |")
    L.append("|---|---|" + "|".join(["---:"] * (len(COLUMNS) - 1) + ["---"]) + "|---|")
    for r in rows(sets):
        cells = [f"**{t}**" if bad else t for t, bad in r.cells()]
        L.append("| " + " | ".join([r.group, r.strategy] + cells
                                   + ["pass" if r.passed else "fail: " + ", ".join(r.failed)])
                 + " |")
    L += ["", "Bold: the figure misses a goal. Longest bad stretch, max penetration and stuck: "
          "the largest of the runs; the worst run: the run with the largest bad-shot fraction.",
          ""]
    if sheet_note:
        L += [sheet_note, ""]
    return L


def html_section(sets, sheet_html):
    e = html.escape

    def code(text):  # `x` -> <code>x</code>, the rest escaped
        return re.sub(r"`([^`]*)`", lambda m: f"<code>{m.group(1)}</code>", e(text))

    H = ["<h2 id='random-play'>Random play</h2>", f"<p>{code(INTRO)}</p>", "<ul>"]
    H += [f"<li>{code(set_text(s))}</li>" for s in sets]
    H += ["</ul>", f"<p>{code(goal_text())}</p>", "<table>",
          "<tr><th>set</th><th>strategy</th>" + "".join(f"<th>{e(c)}</th>" for c in COLUMNS)
          + "<th>goal</th></tr>"]
    prev = None
    for r in rows(sets):
        first = r.group != prev
        prev = r.group
        H.append(f"<tr{' class=first' if first else ''}><td>{e(r.group)}</td>"
                 f"<td>{e(r.strategy)}</td>"
                 + "".join(f"<td class='num{' bad' if bad else ''}'>{e(t)}</td>"
                           for t, bad in r.cells())
                 + f"<td class='{'pass' if r.passed else 'fail'}'>"
                 + e("pass" if r.passed else "fail: " + ", ".join(r.failed)) + "</td></tr>")
    H += ["</table>", "<p>Bold: the figure misses a goal. Longest bad stretch, max penetration "
          "and stuck: the largest of the runs; the worst run: the run with the largest bad-shot "
          "fraction.</p>"]
    if sheet_html:
        H.append(sheet_html)
    return H


# ---------------------------------------------------------------------------------------
# Contact sheet of the CI set


def read_rows(path):
    """The telemetry columns a contact sheet needs."""
    out = []
    with open(path, newline="") as f:
        for rec in csv.DictReader(f):
            out.append({"frame": int(rec["frame"]), "time": float(rec["time"]),
                        "mode": rec["mode"], "bad_shot": int(rec["bad_shot"]),
                        "seen_fraction": float(rec["seen_fraction"]),
                        "screen_height": float(rec["screen_height"]),
                        "shot_fault": rec["shot_fault"]})
    if len(out) < 2:
        raise RandomSetError(f"{path}: fewer than two telemetry rows")
    return out


class SetShot:
    """One of the sheet's shots: a contact_sheets.Shot of one run of the set."""

    def __init__(self, record, shot, dt):
        self.record, self.shot, self.dt = record, shot, dt
        self.level = record["level"]


def sheet_dir(out, level, strategy):
    return os.path.join(out, "sheets", "random-ci", level, strategy)


def worst_across(rset, strategy=CONTACT_STRATEGY, count=contact_sheets.SHOTS_PER_SHEET):
    """(the shots, the number of stretches): the `count` longest bad-shot stretches of the
    strategy's runs in the set, then by lowest seen fraction, then by level and time."""
    shots, stretches = [], 0
    for rec in rset.summary["runs"]:
        if rec["strategy"] != strategy:
            continue
        rows_ = read_rows(os.path.join(rec["out"], "telemetry.csv"))
        dt = rows_[1]["time"] - rows_[0]["time"]
        stretches += len(contact_sheets.bad_stretches(rows_))
        shots += [SetShot(rec, s, dt) for s in contact_sheets.worst_shots(rows_, dt, count)]
    shots.sort(key=lambda s: (-s.shot.length, s.shot.seen, s.level, s.shot.start))
    return shots[:count], stretches


def make_sheet(gamecam, rset, strategies, out, jobs):
    """Renders the CI set's contact sheet and returns (its HTML, a line for report.md), or
    (None, the reason) when the strategies needed were not run."""
    if CONTACT_STRATEGY not in strategies or COMPANION_STRATEGY not in strategies:
        return None, (f"No random-play contact sheet: it shows `{CONTACT_STRATEGY}` beside "
                      f"`{COMPANION_STRATEGY}`, and not both were run.")
    shots, stretches = worst_across(rset)
    e = html.escape
    runs = [r for r in rset.summary["runs"] if r["strategy"] == CONTACT_STRATEGY]
    title = (f"<h3 id='sheet-random-ci'>Contact sheet: the CI set under {e(CONTACT_STRATEGY)}, "
             f"{stretches} bad-shot stretch{'es' if stretches != 1 else ''} in {len(runs)} runs"
             + (f", the {len(shots)} longest" if stretches > len(shots) else "") + "</h3>")
    note = (f"Contact sheet of the CI set (report.html): the {len(shots)} longest of the "
            f"{stretches} bad-shot stretches of its `{CONTACT_STRATEGY}` runs, beside the same "
            f"moment under `{COMPANION_STRATEGY}`.")
    if not shots:
        return (title + f"\n<p class='nobad'>No bad shots: every judged frame of the CI set "
                f"under {e(CONTACT_STRATEGY)} is a good one.</p>"), note
    # One rendering run per level and strategy, for all of that level's moments.
    by_level = {}
    for s in shots:
        by_level.setdefault(s.level, (s.record, set(), s.dt))[1].add(s.shot.frame)
    records = {(r["level"], r["strategy"]): r for r in rset.summary["runs"]}
    tasks = {}
    for level, (rec, frames, dt) in by_level.items():
        size = contact_sheets.sheet_size(rec["script"])
        for strat in (CONTACT_STRATEGY, COMPANION_STRATEGY):
            tasks[(level, strat)] = (rec["script"], strat, sorted(frames),
                                     contact_sheets.frame_rate(dt), size,
                                     sheet_dir(out, level, strat))
    rendered, failures = contact_sheets.render_all(gamecam, jobs, tasks)
    companion_rows = {}
    for (level, strat), d in rendered.items():
        with open(os.path.join(d, "summary.json")) as f:
            got = json.load(f)["state_hash"]
        want = records[(level, strat)]["state_hash"]
        if got != want:
            failures.append(f"{level} / {strat}: the contact sheet's run ({d}) has state "
                            f"hash {got}, the measured run {want}: the pictures would not "
                            "show the measured moments")
        if strat == COMPANION_STRATEGY:
            companion_rows[level] = read_rows(os.path.join(d, "telemetry.csv"))
        os.remove(os.path.join(d, "telemetry.csv"))  # the measured run's, again
    if failures:
        raise RandomSetError(f"{len(failures)} random-play contact-sheet renderings failed "
                             "(--no-sheets skips them):\n  " + "\n  ".join(sorted(failures)))
    H = [title, "<div class='sheet'>"]
    for s in shots:
        fps = contact_sheets.frame_rate(s.dt)
        size = contact_sheets.sheet_size(s.record["script"])
        name = contact_sheets.shot_file(s.shot.frame, fps)
        row = s.shot.row
        imgs = []
        for strat in (CONTACT_STRATEGY, COMPANION_STRATEGY):
            src = contact_sheets.link(out, os.path.join(sheet_dir(out, s.level, strat), name))
            imgs.append(f"<img src='{src}' width='{size[0]}' height='{size[1]}' "
                        f"alt='{e(s.level)} under {e(strat)} at {row['time']:.3f} s'>")
        other = companion_rows.get(s.level)
        other = other[s.shot.frame] if other and s.shot.frame < len(other) else None
        lines = [f"<b>{e(s.level)}, t {row['time']:.3f} s</b> · {e(CONTACT_STRATEGY)}: "
                 f"{e(contact_sheets.caption(row))} · stretch {s.shot.start:.2f}–"
                 f"{s.shot.start + s.shot.length:.2f} s ({s.shot.length:.2f} s)",
                 f"right, {e(COMPANION_STRATEGY)}: "
                 + (e(contact_sheets.caption(other)) if other else "?"),
                 f"<code>gamecam play {e(os.path.relpath(s.record['script'], out))} "
                 f"--avoidance {e(CONTACT_STRATEGY)} --shots-at {row['time']:.3f}</code>"]
        H.append("<figure class='shot'><div class='pair'>" + "".join(imgs) + "</div>"
                 "<figcaption>" + "<br>".join(lines) + "</figcaption></figure>")
    H.append("</div>")
    return "\n".join(H), note
