#!/usr/bin/env python3
"""Our passes in traced games, against the rcg: which are kept, and whether the receiver went.

usage: trace_passes.py GAME_FOLDER... [--team NAME]

Each folder holds one .rcg and traces/ (strength.sh --traces: TEAM_NN.trace and
TEAM_NN.players). A pass is a kick_pass activity whose kick the rcg counts (the player's kick
counter rises the next cycle), the first of its kicks. It is kept when the next player to touch
the ball (kick, catch or tackle counter) within 60 cycles is ours. Through: the target lies more
than 3 m from where the passer believed the receiver (the plain pass aims at him). "Went": the
receiver's own trace says chase within the 8 cycles after the kick.
"""
import argparse
import glob
import math
import os
import re
import sys

SHOW = re.compile(r'^\(show (\d+) ')
BALL = re.compile(r'\(\(b\) (\S+) (\S+) (\S+) (\S+)\)')
PLAYER = re.compile(r'\(\(([lr]) (\d+)\) \S+ \S+ (\S+) (\S+) .*?\(c (\d+) \d+ \d+ (\d+) \d+ \d+ \d+ \d+ (\d+)')


def read_rcg(path):
    """time -> {'ball': (x, y), 'l'/'r': {unum: (x, y, touches)}}, the last show of each cycle."""
    shows = {}
    for line in open(path, errors='replace'):
        m = SHOW.match(line)
        if not m:
            continue
        b = BALL.search(line)
        state = {'ball': (float(b.group(1)), float(b.group(2))), 'l': {}, 'r': {}}
        for part in line.split('((')[1:]:
            p = PLAYER.match('((' + part)
            if p:
                touches = int(p.group(5)) + int(p.group(6)) + int(p.group(7))
                state[p.group(1)][int(p.group(2))] = (float(p.group(3)), float(p.group(4)), touches)
        shows[int(m.group(1))] = state
    return shows


def next_touch(shows, kick_time, passer, side):
    """(side, unum) of the first touch after the passer's kick (his own next 2 cycles excluded)."""
    for t in range(kick_time + 2, kick_time + 61):
        now, before = shows.get(t), shows.get(t - 1)
        if not now or not before:
            continue
        for s in (side, 'r' if side == 'l' else 'l'):
            for unum, (_, _, touches) in now[s].items():
                was = before[s].get(unum)
                if was and touches > was[2] and not (s == side and unum == passer and t <= kick_time + 3):
                    return s, unum
    return None


def read_trace(path):
    rows = {}
    for line in open(path):
        if line.startswith('#'):
            continue
        f = line.split()
        if len(f) >= 4:
            rows[int(f[0])] = f
    return rows


def read_players(path):
    """time -> the TEAM_NN.players line's fields after the time."""
    held = {}
    for line in open(path):
        f = line.split()
        if f and not f[0].startswith('#'):
            held[int(f[0])] = f[1:]
    return held


def believed(held, time, unum):
    """Where the player believed teammate `unum` at `time` (None if not held)."""
    f = held.get(time, [])
    for i in range(0, len(f) - 4, 5):
        if f[i] == 't' and int(f[i + 1]) == unum:
            return float(f[i + 2]), float(f[i + 3])
    return None


def passes_of_game(folder, team):
    rcgs = glob.glob(os.path.join(folder, '*.rcg'))
    if len(rcgs) != 1:
        raise SystemExit(f'{folder}: expected one .rcg, found {len(rcgs)}')
    shows = read_rcg(rcgs[0])
    side = 'l' if team in os.path.basename(rcgs[0]).split('-vs-')[0] else 'r'
    traces = {int(re.search(r'_(\d+)\.trace$', p).group(1)): p
              for p in glob.glob(os.path.join(folder, 'traces', team + '_*.trace'))}
    if not traces:
        raise SystemExit(f'{folder}/traces: no {team}_NN.trace (play with strength.sh --traces)')
    acts = {u: read_trace(p) for u, p in traces.items()}
    held = {u: read_players(p.replace('.trace', '.players')) for u, p in traces.items()}
    found = []
    for unum, rows in acts.items():
        last_pass = -10
        for t in sorted(rows):
            f = rows[t]
            if f[1] != 'play_on' or not f[2].startswith('kick_pass@'):
                continue
            me_now, me_next = shows.get(t, {}).get(side, {}).get(unum), shows.get(t + 1, {}).get(side, {}).get(unum)
            if not me_now or not me_next or me_next[2] <= me_now[2]:
                continue  # no kick went out
            first, last_pass = t - last_pass > 4, t
            if not first:
                continue
            receiver, tx, ty = f[2].split('@')[1].split(',')
            receiver, target = int(receiver), (float(tx), float(ty))
            if side == 'r':  # the trace is in the team frame, the rcg in the left team's
                target = (-target[0], -target[1])
            where = believed(held[unum], t, receiver)
            if where and side == 'r':
                where = (-where[0], -where[1])
            through = where is not None and math.dist(where, target) > 3.0
            touch = next_touch(shows, t, unum, side)
            went = any(acts.get(receiver, {}).get(k, [0, 0, ''])[2] == 'chase' for k in range(t + 1, t + 9))
            found.append({'kept': touch is not None and touch[0] == side, 'through': through, 'went': went})
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('folders', nargs='+')
    ap.add_argument('--team', default='Fuzzball')
    a = ap.parse_args()
    passes = [p for folder in a.folders for p in passes_of_game(folder, a.team)]
    if not passes:
        print('no passes found')
        return 0

    def line(name, sel):
        if sel:
            kept = sum(p['kept'] for p in sel)
            went = sum(p['went'] for p in sel)
            print(f'{name}: {len(sel)}, kept {kept} ({100 * kept / len(sel):.0f} %), '
                  f'receiver went {went} ({100 * went / len(sel):.0f} %)')
    line('passes', passes)
    line('to the receiver', [p for p in passes if not p['through']])
    line('through', [p for p in passes if p['through']])
    return 0


if __name__ == '__main__':
    sys.exit(main())
