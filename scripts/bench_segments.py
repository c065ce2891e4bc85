#!/usr/bin/env python3
"""Measures splitting the main job (the tour, 720p, overlay, H.264) with `--segment`:
as one process, as 2 segments in parallel with LP_NUM_THREADS=1 each, as 2 segments with
llvmpipe's default threads, each 2-segment run followed by `gamecam join`; and the tour
simulated headless (`--no-render`: what a segment pays for the frames before it).
Wall and CPU seconds (every process, ffmpeg included), rounds interleaved.

usage: scripts/bench_segments.py [ROUNDS]   (from the source tree, after building)
"""
import json
import os
import resource
import shutil
import subprocess
import sys
import time

EXE = 'build/game/demo/gamecam'
OUT = 'out/bench_segments'


def run_all(cmds, env_extra=None):
    """Runs the commands in parallel; wall s, CPU s of them all (children reaped)."""
    env = dict(os.environ)
    env.update(env_extra or {})
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    procs = [subprocess.Popen(c, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
             for c in cmds]
    errors = [p.communicate()[1] for p in procs]
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    for p, e in zip(procs, errors):
        if p.returncode != 0:
            sys.exit(f'{p.args} failed ({p.returncode}):\n{e.decode()[-2000:]}')
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def segments(folder, n=2):
    return [[EXE, 'play', 'scripts/tour.yaml', '--overlay', '--segment', f'{k}/{n}', '--out',
             f'{folder}/{k}', '--video', f'{folder}/{k}/tour.mp4', '-q'] for k in range(1, n + 1)]


def segment_walls(folder, n=2):
    return [json.load(open(f'{folder}/{k}/segment.json'))['wall_time_s'] for k in range(1, n + 1)]


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    shutil.rmtree(OUT, ignore_errors=True)
    rows = []
    for r in range(rounds):
        first = len(rows)
        d = f'{OUT}/{r}'
        w, c = run_all([[EXE, 'play', 'scripts/tour.yaml', '--overlay', '--out', f'{d}/one',
                         '--video', f'{d}/one/tour.mp4', '-q']])
        rows.append(('one process', w, c, ''))
        for name, env in (('2 segments, LP_NUM_THREADS=1', {'LP_NUM_THREADS': '1'}),
                          ('2 segments, default threads', {})):
            folder = f'{d}/{len(rows)}'
            w, c = run_all(segments(folder), env)
            each = ', '.join(f'{x:.1f}' for x in segment_walls(folder))
            rows.append((name, w, c, f'segments {each} s'))
            w, c = run_all([[EXE, 'join', f'{folder}/joined', f'{folder}/1', f'{folder}/2']])
            rows.append(('  join', w, c, ''))
        w, c = run_all([[EXE, 'play', 'scripts/tour.yaml', '--no-render', '--out',
                         f'{d}/sim', '-q']])
        rows.append(('headless simulation', w, c, ''))
        for name, w, c, note in rows[first:]:
            print(f'{name:32s} wall {w:7.2f} s  CPU {c:7.2f} s  {note}', flush=True)


if __name__ == '__main__':
    main()
