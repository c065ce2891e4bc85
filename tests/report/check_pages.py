#!/usr/bin/python3
"""Opens gamecam's report pages in a real browser: headless Debian Chromium driven by
chromium-driver through python3-selenium (scripts/install-deps test). One CTest test per case.

    check_pages.py --gamecam PATH --source DIR --work DIR CASE

Each page must load with every <img> decoded (naturalWidth > 0), no SEVERE entry in the
browser's console log (a missing file, a script error, console.error) and the rows its inputs
call for; a PNG screenshot of each page is kept in --work for a person to look at.
Exit 0 pass, 1 fail, 77 skip (Chromium cannot start here: CTest's SKIP_RETURN_CODE).
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import urllib.parse

SKIP = 77
CHROMIUM = "/usr/bin/chromium"
DRIVER = "/usr/bin/chromedriver"
# The golden set failed on purpose: short, and its goldens are committed.
GOLDEN_SET = os.path.join("situations", "f_angle_floor")
MAX_SCREENSHOT_HEIGHT = 16000  # px: Chromium's texture limit is 16384


def fail(msg):
    print(f"FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


def skip(msg):
    print(f"SKIP: {msg}")
    sys.exit(SKIP)


class Browser:
    """One headless Chromium; skips the test (exit 77) when it cannot start."""

    def __init__(self):
        try:
            from selenium import webdriver
            from selenium.common.exceptions import WebDriverException
            from selenium.webdriver.chrome.service import Service
        except ImportError as e:
            skip(f"python3-selenium is not installed ({e}); run scripts/install-deps test")
        for path in (CHROMIUM, DRIVER):
            if not os.access(path, os.X_OK):
                skip(f"{path} is missing; run scripts/install-deps test")
        options = webdriver.ChromeOptions()
        options.binary_location = CHROMIUM
        # --no-sandbox: the tests may run as root, where Chromium's sandbox refuses to start.
        for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                    "--allow-file-access-from-files", "--window-size=1280,900",
                    "--hide-scrollbars"):
            options.add_argument(arg)
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        try:
            self.driver = webdriver.Chrome(service=Service(DRIVER), options=options)
        except WebDriverException as e:
            skip(f"Chromium cannot start here: {str(e).strip().splitlines()[0]}")
        self.driver.set_page_load_timeout(60)

    def quit(self):
        self.driver.quit()

    def open(self, page, screenshot):
        """Loads `page` (a file), waits for every image, keeps a full-page screenshot at
        `screenshot` and returns (problems, dom): the broken images and console errors, and
        the driver to query the page with."""
        d = self.driver
        d.get("file://" + urllib.parse.quote(os.path.abspath(page)))
        # The load event has fired (get() waits for it); decoding may still be going on.
        d.execute_async_script(
            "const done = arguments[arguments.length - 1];"
            "Promise.all(Array.from(document.images).map(i => i.decode().catch(() => null)))"
            ".then(() => done(true));")
        images = d.execute_script(
            "return Array.from(document.images).map(i => "
            "({src: i.getAttribute('src'), url: i.currentSrc || i.src, complete: i.complete,"
            "  width: i.naturalWidth}))")
        problems = [f"image {i['src']} did not load ({i['url']})"
                    for i in images if not i["complete"] or i["width"] <= 0]
        for entry in d.get_log("browser"):
            if entry["level"] == "SEVERE":
                problems.append(f"console error: {entry['message']}")
        height = d.execute_script("return document.documentElement.scrollHeight")
        d.set_window_size(1280, max(600, min(int(height) + 40, MAX_SCREENSHOT_HEIGHT)))
        if not d.save_screenshot(screenshot):
            problems.append(f"no screenshot written to {screenshot}")
        d.set_window_size(1280, 900)
        print(f"{page}: {len(images)} images, screenshot {screenshot} ({height} px high)")
        return problems, images

    def rows(self, table_index, cells=2):
        """The first `cells` texts of every data row of the page's table number
        `table_index` (0-based; header rows, made of <th>, left out)."""
        return [tuple(r) for r in self.driver.execute_script(
            "const t = document.querySelectorAll('table')[arguments[0]];"
            "if (!t) return [];"
            "return Array.from(t.rows).filter(r => r.cells.length && r.cells[0].tagName == 'TD')"
            ".map(r => Array.from(r.cells).slice(0, arguments[1]).map(c => c.innerText.trim()));",
            table_index, cells)]

    def query(self, script, *args):
        return self.driver.execute_script(script, *args)


def expect_clean(problems, page):
    if problems:
        fail(f"{page}:\n  " + "\n  ".join(problems))


# --- the golden report -----------------------------------------------------------------------

def fail_a_golden(args, report):
    """Plays GOLDEN_SET against a copy of its goldens with one shot painted over (a
    'different' verdict with a diff image) and one halved ('size mismatch', no diff), as
    `gamecam golden check` in the golden tests does, into `report`. Returns the two shots."""
    from PIL import Image, ImageDraw  # python3-pil (scripts/install-deps test)

    goldens = os.path.join(args.work, "goldens")
    shutil.rmtree(goldens, ignore_errors=True)
    shutil.rmtree(report, ignore_errors=True)
    source = os.path.join(args.source, "tests", "golden", GOLDEN_SET)
    shutil.copytree(source, os.path.join(goldens, GOLDEN_SET))
    with open(os.path.join(source, "golden.json")) as f:
        shots = json.load(f)["shots"]
    painted, halved = shots[0], shots[1]
    path = os.path.join(goldens, GOLDEN_SET, painted + ".png")
    image = Image.open(path).convert("RGBA")
    ImageDraw.Draw(image).rectangle((200, 150, 520, 400), fill=(255, 0, 255, 255))
    image.save(path)
    path = os.path.join(goldens, GOLDEN_SET, halved + ".png")
    image = Image.open(path)
    image.resize((image.width // 2, image.height // 2)).save(path)

    script = os.path.join(args.source, "scripts", GOLDEN_SET + ".yaml")
    cmd = [args.gamecam, "golden", "check", script, "--goldens", goldens, "--report", report]
    print("$ " + " ".join(cmd))
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=500)
    print(proc.stdout, end="")
    print(proc.stderr, end="", file=sys.stderr)
    if proc.returncode != 1:
        fail(f"gamecam golden check exited {proc.returncode}, expected 1 (shots differ)")
    return painted, halved


def golden_report(args):
    report = os.path.join(args.work, "golden-report")
    painted, halved = fail_a_golden(args, report)
    page = os.path.join(report, "report.html")
    if not os.path.isfile(page):
        fail(f"{page} was not written")
    group = GOLDEN_SET
    browser = Browser()
    try:
        problems, images = browser.open(page, os.path.join(args.work, "golden-report.png"))
        expect_clean(problems, page)
        want = sorted([(group, painted, "different"), (group, halved, "size mismatch")],
                      key=lambda r: r[1])
        got = browser.rows(0, cells=3)
        if got != want:
            fail(f"{page}: summary rows {got}, expected {want}")
        sections = browser.query(
            "return Array.from(document.querySelectorAll('section.shot')).map(s => "
            "({id: s.id, title: s.querySelector('h2').innerText,"
            "  images: Array.from(s.querySelectorAll('img')).map(i => i.alt),"
            "  missing: s.querySelectorAll('.missing').length}))")
        by_id = {s["id"]: s for s in sections}
        for shot, alts, missing in ((painted, ["expected", "actual", "diff"], 0),
                                    (halved, ["expected", "actual"], 1)):
            s = by_id.get(f"{group.replace('/', '_')}--{shot}")
            if s is None:
                fail(f"{page}: no section for {shot} (sections: {list(by_id)})")
            if s["images"] != alts or s["missing"] != missing:
                fail(f"{page}: {shot} shows images {s['images']} and {s['missing']} missing "
                     f"notes, expected {alts} and {missing}")
        sizes = {(i["src"], i["width"]) for i in images}
        if (f"{group.replace('/', '_')}--{halved}.expected.png", 640) not in sizes:
            fail(f"{page}: the halved golden does not show 640 px wide: {sorted(sizes)}")
        # The anchors of the summary table lead to the sections.
        broken = browser.query(
            "return Array.from(document.querySelectorAll('table a[href^=\"#\"]'))"
            ".map(a => decodeURIComponent(a.getAttribute('href').slice(1)))"
            ".filter(id => !document.getElementById(id))")
        if broken:
            fail(f"{page}: summary links to missing sections {broken}")
    finally:
        browser.quit()
    print(f"ok ({len(images)} images, rows {want})")


# --- the situations report -------------------------------------------------------------------

def situations_page(browser, page, shot_name, pairs, random_rows):
    """Checks one scripts/report page: clean, the metrics rows `pairs`, one plot per script
    and, when `random_rows` is given, those rows in the random-play table."""
    problems, images = browser.open(page, shot_name)
    expect_clean(problems, page)
    got = browser.rows(0)
    if got != pairs:
        fail(f"{page}: metrics rows {got}, expected {pairs}")
    srcs = {i["src"] for i in images}
    for name in dict.fromkeys(n for n, _ in pairs):
        if f"{name}.png" not in srcs:
            fail(f"{page}: no plot {name}.png among the images")
    sheets = [s for s in srcs if s.startswith("sheets/")]
    if random_rows is not None:
        got = browser.query(
            "const h = document.getElementById('random-play');"
            "let t = h; while (t && t.tagName != 'TABLE') t = t.nextElementSibling;"
            "if (!t) return null;"
            "return Array.from(t.rows).filter(r => r.cells[0].tagName == 'TD')"
            ".map(r => [r.cells[0].innerText.trim(), r.cells[1].innerText.trim()]);")
        if got is None or [tuple(r) for r in got] != random_rows:
            fail(f"{page}: random-play rows {got}, expected {random_rows}")
    print(f"ok {page}: {len(images)} images ({len(sheets)} contact-sheet pictures), "
          f"{len(pairs)} metrics rows")


def situations_report(args):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import check_report as cr  # the pages its cases wrote (the report_pages fixture)

    pages = [
        (os.path.join(args.report_work, "two-by-two", "report.html"),
         [(s, k) for s in cr.SITUATIONS for k in cr.STRATEGIES], None),
        (os.path.join(args.report_work, "random", "report.html"),
         [("h_same_height", k) for k in cr.RANDOM_STRATEGIES],
         [(g, s) for g, _, _ in cr.RANDOM_GROUPS for s in cr.RANDOM_STRATEGIES]),
    ]
    for page, _, _ in pages:
        if not os.path.isfile(page):
            fail(f"{page} is missing: run the report tests first (ctest -L report)")
    browser = Browser()
    try:
        for page, pairs, random_rows in pages:
            shot = os.path.join(args.work, os.path.basename(os.path.dirname(page)) + "-report.png")
            situations_page(browser, page, shot, pairs, random_rows)
    finally:
        browser.quit()


# --- the checker itself ----------------------------------------------------------------------

def catches_broken_pages(args):
    """A page with a missing picture and a script error must be caught: the checks above can
    fail."""
    folder = os.path.join(args.work, "broken-page")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    page = os.path.join(folder, "report.html")
    with open(page, "w") as f:
        f.write("<!DOCTYPE html><html><head><meta charset='utf-8'><title>t</title></head><body>"
                "<table><tr><th>a</th></tr><tr><td>x</td><td>y</td></tr></table>"
                "<img src='no-such.png' alt='gone'>"
                "<script>undefinedFunction();</script></body></html>")
    browser = Browser()
    try:
        problems, _ = browser.open(page, os.path.join(folder, "broken.png"))
        rows = browser.rows(0)
    finally:
        browser.quit()
    text = "\n".join(problems)
    for words in ("image no-such.png did not load", "undefinedFunction"):
        if words not in text:
            fail(f"the broken page's problems do not mention '{words}': {problems}")
    if rows != [("x", "y")]:
        fail(f"rows of the broken page {rows}, expected [('x', 'y')]")
    print(f"ok: caught {len(problems)} problems")


def main():
    ap = argparse.ArgumentParser()
    for a in ("--gamecam", "--source", "--work", "--report-work"):
        ap.add_argument(a, required=True)
    ap.add_argument("case")
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    cases = {"OpensTheGoldenReport": golden_report,
             "OpensTheSituationsReports": situations_report,
             "CatchesABrokenImageAndAScriptError": catches_broken_pages}
    if args.case not in cases:
        fail(f"unknown case {args.case} (cases: {', '.join(cases)})")
    cases[args.case](args)


if __name__ == "__main__":
    main()
