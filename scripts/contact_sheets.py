"""Contact sheets of the worst shots, for scripts/report.py.

Per script and strategy: the bad-shot stretches of its telemetry (runs of consecutive judged
frames with bad_shot 1; first person is not judged and ends a stretch), the worst frame of each
(lowest seen fraction, then the largest screen height, then the one nearest the stretch's
middle), the SHOTS_PER_SHEET longest stretches first (then by lowest seen fraction), each
rendered small by `gamecam play SCRIPT --avoidance S --shots-at T,... --overlay --size WxH` and
shown beside the same moment under the default strategy, DEFAULT_STRATEGY.
"""

import concurrent.futures
import html
import os
import re
import subprocess
import urllib.parse

SHOTS_PER_SHEET = 6
DEFAULT_STRATEGY = "smart"
SHEET_WIDTH = 320  # pixels; the height keeps the script's aspect ratio (180 for 16:9)


class Shot:
    """The worst frame of one bad-shot stretch."""

    def __init__(self, rows, first, last, worst, dt):
        self.row = rows[worst]
        self.frame = self.row["frame"]
        self.start = rows[first]["time"]
        self.length = (last - first + 1) * dt
        self.seen = self.row["seen_fraction"]
        self.height = self.row["screen_height"]
        self.fault = self.row["shot_fault"]


def bad_stretches(rows):
    """(first, last) row indices of each run of consecutive judged bad shots."""
    out, start = [], None
    for i, r in enumerate(rows):
        bad = r["mode"] != "first_person" and r["bad_shot"] == 1
        if bad and start is None:
            start = i
        elif not bad and start is not None:
            out.append((start, i - 1))
            start = None
    if start is not None:
        out.append((start, len(rows) - 1))
    return out


def worst_of(rows, first, last):
    middle = 0.5 * (first + last)
    return min(range(first, last + 1), key=lambda i: (
        rows[i]["seen_fraction"], -rows[i]["screen_height"], abs(i - middle), i))


def worst_shots(rows, dt, count=SHOTS_PER_SHEET):
    """The sheet's shots: one per stretch, longest first, then by lowest seen fraction."""
    shots = [Shot(rows, a, b, worst_of(rows, a, b), dt) for a, b in bad_stretches(rows)]
    shots.sort(key=lambda s: (-s.length, s.seen, s.start))
    return shots[:count]


def frame_rate(dt):
    """Scripts have whole frame rates (the loader rejects fractions)."""
    return round(1.0 / dt)


def shot_time(frame, fps):
    """The --shots-at value of a frame: enough decimals to land on it (frame at or after)."""
    return f"{frame / fps:.9f}"


def shot_file(frame, fps):
    """The name gamecam gives that screenshot (at_<time with 3 decimals>.png)."""
    return f"at_{float(shot_time(frame, fps)):.3f}.png"


def sheet_size(script_path):
    """(width, height): SHEET_WIDTH wide at the script's aspect ratio (its `resolution`, else
    gamecam's default 1280 x 720), so the camera, which depends on the aspect, is the same as
    in the measured run."""
    w, h = 1280, 720
    with open(script_path) as f:
        m = re.search(r"^resolution:\s*\[\s*(\d+)\s*,\s*(\d+)\s*\]", f.read(), re.MULTILINE)
    if m:
        w, h = int(m.group(1)), int(m.group(2))
    return SHEET_WIDTH, max(16, round(SHEET_WIDTH * h / w))


def plan(names, strategies, runs):
    """{(script, strategy): sorted frames to render}: each sheet's shots under its strategy,
    and every sheet's moments of a script under DEFAULT_STRATEGY too."""
    jobs = {}
    for name in names:
        for strat in strategies:
            run = runs[(name, strat)]
            frames = {s.frame for s in worst_shots(run.rows, run.dt)}
            if not frames:
                continue
            jobs.setdefault((name, strat), set()).update(frames)
            jobs.setdefault((name, DEFAULT_STRATEGY), set()).update(frames)
    return {k: sorted(v) for k, v in jobs.items()}


def sheet_dir(out, name, strategy):
    return os.path.join(out, "sheets", name, strategy)


def render_command(gamecam, script, strategy, frames, fps, size, out_dir):
    return [gamecam, "play", script, "--avoidance", strategy, "--overlay", "--size",
            f"{size[0]}x{size[1]}", "--shots-at", ",".join(shot_time(f, fps) for f in frames),
            "--out", out_dir, "-q"]


def render(gamecam, script, strategy, frames, fps, size, out_dir):
    """Renders the frames; keeps the at_*.png, telemetry.csv and summary.json (for the
    captions and the state-hash check; the caller drops the telemetry), drops the script's own
    screenshots."""
    os.makedirs(out_dir, exist_ok=True)
    cmd = render_command(gamecam, script, strategy, frames, fps, size, out_dir)
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode == 0:
        keep = {shot_file(f, fps) for f in frames} | {"telemetry.csv", "summary.json"}
        for f in os.listdir(out_dir):
            if f.endswith(".png") and f not in keep:
                os.remove(os.path.join(out_dir, f))
    return cmd, proc


def render_all(gamecam, jobs, tasks):
    """Runs render() for each task, `jobs` at once. `tasks` maps a key to (script, strategy,
    frames, fps, size, out_dir). Returns ({key: out_dir} of the renderings that succeeded, [one
    message per failure, naming the key's parts, the command and its output])."""
    done, failures = {}, []
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(render, gamecam, *task): key for key, task in tasks.items()}
        for fut in concurrent.futures.as_completed(futures):
            key = futures[fut]
            label = " / ".join(str(k) for k in key)
            try:
                cmd, proc = fut.result()
            except OSError as err:
                failures.append(f"{label}: cannot run {gamecam}: {err}")
                continue
            if proc.returncode != 0:
                msg = proc.stderr.strip() or proc.stdout.strip() or "(no output)"
                failures.append(f"{label}: exit {proc.returncode}: {' '.join(cmd)}\n    {msg}")
                continue
            done[key] = tasks[key][5]
    return done, failures


def caption(row):
    """The judgement of a telemetry row, as the HUD gives it."""
    if row["mode"] == "first_person":
        return "first person: not judged"
    verdict = "good shot" if row["bad_shot"] == 0 else "BAD: " + row["shot_fault"]
    return (f"{verdict}, seen {100 * row['seen_fraction']:.0f} %, "
            f"height {100 * row['screen_height']:.0f} %")


def link(out, path):
    return urllib.parse.quote(os.path.relpath(path, out).replace(os.sep, "/"))


def sheet_html(out, name, strategy, run, default_rows, size):
    """One sheet's HTML (a heading and its shots), images linked relatively from `out`."""
    e = html.escape
    shots = worst_shots(run.rows, run.dt)
    stretches = bad_stretches(run.rows)
    fps = frame_rate(run.dt)
    H = [f"<h4 id='sheet-{e(name)}-{e(strategy)}'>{e(name)} under {e(strategy)}: "]
    if not shots:
        H[0] += "no bad shots</h4>"
        H.append(f"<p class='nobad'>No bad shots: every judged frame of {e(name)} under "
                 f"{e(strategy)} is a good one.</p>")
        return "\n".join(H)
    n = len(stretches)
    H[0] += f"{n} bad-shot stretch{'es' if n != 1 else ''}"
    H[0] += (f", the {len(shots)} longest</h4>" if n > len(shots) else "</h4>")
    H.append("<div class='sheet'>")
    for s in shots:
        mine = os.path.join(sheet_dir(out, name, strategy), shot_file(s.frame, fps))
        theirs = os.path.join(sheet_dir(out, name, DEFAULT_STRATEGY), shot_file(s.frame, fps))
        imgs = [f"<img src='{link(out, mine)}' width='{size[0]}' height='{size[1]}' "
                f"alt='{e(name)} under {e(strategy)} at {s.row['time']:.3f} s'>"]
        lines = [f"<b>t {s.row['time']:.3f} s</b> · {e(strategy)}: {e(caption(s.row))} · "
                 f"stretch {s.start:.2f}–{s.start + s.length:.2f} s ({s.length:.2f} s)"]
        if strategy != DEFAULT_STRATEGY:
            imgs.append(f"<img src='{link(out, theirs)}' width='{size[0]}' height='{size[1]}' "
                        f"alt='{e(name)} under {DEFAULT_STRATEGY} at {s.row['time']:.3f} s'>")
            other = default_rows[s.frame] if default_rows else None
            lines.append(f"right, {DEFAULT_STRATEGY}: " + (e(caption(other)) if other else "?"))
        else:
            lines.append("(the default strategy)")
        H.append("<figure class='shot'><div class='pair'>" + "".join(imgs) + "</div>"
                 "<figcaption>" + "<br>".join(lines) + "</figcaption></figure>")
    H.append("</div>")
    return "\n".join(H)
