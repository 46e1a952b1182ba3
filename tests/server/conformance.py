#!/usr/bin/env python3
"""Conformance of fuzzball-server with recordings of the real rcssserver 19.

Replays scenarios of ../shared/rcss-traces and of the repository's own recordings
(tests/data/rcss-traces, made with the same tool) through a server binary with rcsstrace (over UDP,
exactly the recorded round sequence) and compares, cycle by cycle,
  * truth.jsonl (noise-off scenarios): ball / player positions and velocities (1e-3),
    body / neck (0.1 deg), stamina (1), effort / recovery / capacity (1e-4), play mode;
  * the messages every recorded client received after the view-sync line: the same sequence
    of messages; sense_body / fullstate / hear / see / see_global field by field (integers
    and names exact, reals to print precision; in see messages the probabilistic fields of
    the v18+ model between 20 and 40 m are compared only where both runs contain them, before
    v18 also the team name between 40 and 60 m);
  * noise-off scenarios: every player's collision and card state bits and his view in every
    (show ...) of game.rcg;
  * scenarios with online coaches or players sent off run through the repository's
    rcsstrace_ext.py (tests/data/rcss-traces), whose coach logs are compared like the others;
  * every client's init burst (init reply, server_param, player_param, player_type; the port
    numbers masked) and whether it got (ok synch_see) at connection;
  * a penalty shoot-out: the server is told the goal and the first taker rcssserver drew
    (its generator is seeded from the clock), read off the referee's messages;
  * keepaway: the server is told where rcssserver put every player at each reset (drawn
    from the same generator), read off the recorded truth at each `training Keepaway 1`;
  * scenarios of protocol < 18: the server is told where the recording's first step fell in
    rcssserver's 300 ms visual-tick period (classic_see_phase), and the see messages of time 0
    (a counter since the connection decides them) are left out;
  * noisy scenarios (default noise; our draws are not rcssserver's), over the whole run:
    per cycle the same messages in the same order, hear / replies / think exact (the
    direction of a heard player masked), sense_body except speed, collision and arm target,
    see_global's objects; the referee's calls and the play modes in the same order, each in
    the same stretch between two trainer ball placements, except where the noise decides
    whether the untouched ball leaves the pitch (marginal_segments). fuzzball-server runs
    with --seed (default 1), so a noisy run gives the same result every time.
Prints a table and exits 1 if a scenario fails; without the recordings it exits 77 (CTest:
skipped), or 1 when the environment says CI (CI=true), where a missing folder must not pass.
The folder: --shared, else FUZZBALL_SHARED_DIR, else ../shared beside the source tree (it also
holds rcsstrace, so the repository's recordings need it too). A scenario name is looked up in
../shared/rcss-traces first, then in tests/data/rcss-traces.

  conformance.py --server BIN [--shared DIR] [--port BASE] [--out DIR] [--seed N] [SCENARIO ...]
"""
import argparse
import importlib.util
import json
import math
import os
import re
import sys
import tempfile

SKIP = 77
REPO_TRACES = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'data', 'rcss-traces')


def trace_dirs(shared):
    return [os.path.normpath(os.path.join(shared, 'rcss-traces')), os.path.normpath(REPO_TRACES)]


def scenario_dir(shared, name):
    for d in trace_dirs(shared):
        if os.path.isfile(os.path.join(d, name, 'scenario.json')):
            return os.path.join(d, name)
    raise SystemExit('scenario %s not found in %s' % (name, ' or '.join(trace_dirs(shared))))


def running_in_ci():
    # the same rule as tests/core/shared_data.hpp
    return os.environ.get('CI', '').strip().lower() in ('true', '1', 'yes')


def load_rcsstrace(shared):
    path = os.path.join(shared, 'tools', 'rcsstrace', 'rcsstrace.py')
    spec = importlib.util.spec_from_file_location('rcsstrace', path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def load_rcsstrace_ext():
    """The repository's additions to rcsstrace (online coaches, players sent off)."""
    path = os.path.join(REPO_TRACES, 'rcsstrace_ext.py')
    spec = importlib.util.spec_from_file_location('rcsstrace_ext', path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def angle_diff(a, b):
    d = (a - b) % 360.0
    return min(d, 360.0 - d)


class Worst:
    def __init__(self):
        self.v = {}
        self.where = {}

    def add(self, key, err, where):
        if err > self.v.get(key, -1.0):
            self.v[key] = err
            self.where[key] = where


TOL = {'pos': 1e-3, 'vel': 1e-3, 'angle': 0.1, 'stamina': 1.0, 'effort': 1e-4,
       'recovery': 1e-4, 'capacity': 1e-4}


SHOW_PLAYER = re.compile(r'\(\(([lr]) (\d+)\) \d+ (0x[0-9a-f]+|0) [^(]*\(v ([hl]) ([-\d.e]+)\)')


# The state bits compared: the collisions (ball_to_player 0x40 with ball_collide 0x400,
# player 0x800, post 0x10000) and the cards (yellow 0x40000, red 0x80000, which a sent-off
# player keeps). Not yet the others: rcssserver also sets kick 0x2 with
# kick_fault, catch 0x10 with catch_fault, keeps tackle 0x1000 while a tackle lasts, and sets
# back_pass 0x4000 and free_kick_fault 0x8000 on the offender; fuzzball-server does not.
RCG_STATE_BITS = 0x40 | 0x400 | 0x800 | 0x10000 | 0x40000 | 0x80000


def show_states(path):
    """Per (show ...) line of a game log: its time and every player's compared state bits and
    view (quality and width: a sent-off player keeps his)."""
    with open(path, encoding='latin-1') as f:
        return [(line.split(' ', 2)[1], [(side, unum, '0x%x %s %s' % (int(st, 16) & RCG_STATE_BITS, q, vw))
                                         for side, unum, st, q, vw in SHOW_PLAYER.findall(line)])
                for line in f if line.startswith('(show ')]


def compare_rcg_states(rec_path, mine_path, problems):
    """The players' collision and card bits and their view in every (show ...) of the game logs
    (sense_body's collision field has no ball_to_player)."""
    rec, mine = show_states(rec_path), show_states(mine_path)
    if len(rec) != len(mine):
        problems.append('game.rcg: %d show lines vs %d' % (len(rec), len(mine)))
    bad = [(r, m) for r, m in zip(rec, mine) if r != m]
    if bad:
        (t, a), (_, b) = bad[0]
        diff = [(x, y) for x, y in zip(a, b) if x != y]
        problems.append('game.rcg: player states differ in %d shows, first at time %s: %s vs %s'
                        % (len(bad), t, ['%s%s %s' % x for x, _ in diff[:3]], [y[2] for _, y in diff[:3]]))
    return len(bad)


def compare_truth(rec_path, our_path, worst, problems):
    rec = [json.loads(l) for l in open(rec_path)]
    our = [json.loads(l) for l in open(our_path)]
    if len(rec) != len(our):
        problems.append('truth: %d recorded steps, %d ours' % (len(rec), len(our)))
    pm_bad = 0
    for r, o in zip(rec, our):
        k = r['step']
        if r.get('time') != o.get('time'):
            problems.append('step %d: time %s vs %s' % (k, r.get('time'), o.get('time')))
        if r.get('playmode') != o.get('playmode'):
            pm_bad += 1
            if pm_bad <= 3:
                problems.append('step %d: playmode %s vs %s' % (k, r.get('playmode'), o.get('playmode')))
        rb, ob = r['ball'], o['ball']
        worst.add('pos', max(abs(rb['x'] - ob['x']), abs(rb['y'] - ob['y'])), 'step %d ball' % k)
        worst.add('vel', max(abs(rb['vx'] - ob['vx']), abs(rb['vy'] - ob['vy'])), 'step %d ball' % k)
        ours = {(p['side'], p['unum']): p for p in o['players']}
        for p in r['players']:
            q = ours.get((p['side'], p['unum']))
            who = 'step %d %s%d' % (k, p['side'], p['unum'])
            if q is None:
                problems.append(who + ': missing')
                continue
            worst.add('pos', max(abs(p['x'] - q['x']), abs(p['y'] - q['y'])), who)
            worst.add('vel', max(abs(p['vx'] - q['vx']), abs(p['vy'] - q['vy'])), who)
            worst.add('angle', max(angle_diff(p['body'], q['body']), angle_diff(p['neck'], q['neck'])), who)
            for key in ('stamina', 'effort', 'recovery', 'capacity'):
                worst.add(key, abs(p[key] - q[key]), who)
            if p.get('type') != q.get('type'):
                problems.append(who + ': type %s vs %s' % (p.get('type'), q.get('type')))
            if p.get('flags') != q.get('flags'):
                worst.add('flags', 1, who)
    if pm_bad:
        worst.add('playmode', pm_bad, '')
    return len(rec)


# ---- message comparison ---------------------------------------------------------------

_TOK = re.compile(r'\(|\)|"[^"]*"|[^\s()"]+')


def parse(text):
    stack = [[]]
    for m in _TOK.finditer(text):
        t = m.group(0)
        if t == '(':
            stack.append([])
        elif t == ')':
            if len(stack) < 2:
                return None
            n = stack.pop()
            stack[-1].append(n)
        else:
            stack[-1].append(t)
    if len(stack) != 1 or not stack[0]:
        return None
    return stack[0][0]


def is_num(t):
    try:
        float(t)
        return True
    except (TypeError, ValueError):
        return False


def same_tree(a, b, rel):
    """Structural equality; numbers equal within rel (relative) or exactly for integers."""
    if isinstance(a, list) or isinstance(b, list):
        if not (isinstance(a, list) and isinstance(b, list)) or len(a) != len(b):
            return False
        return all(same_tree(x, y, rel) for x, y in zip(a, b))
    if a == b:
        return True
    if is_num(a) and is_num(b):
        x, y = float(a), float(b)
        if re.match(r'^-?\d+$', a) and re.match(r'^-?\d+$', b) and rel == 0:
            return x == y
        return abs(x - y) <= rel * max(1.0, abs(x), abs(y))
    return False


def see_objects(tree):
    out = []
    for item in tree[2:]:
        if isinstance(item, list) and item and isinstance(item[0], list):
            out.append(item)
    return out


def obj_key(o):
    name = o[0]
    if name and name[0] == 'p' and len(name) >= 2:
        return ('p', name[1])  # team (unum may be hidden between 20 and 40 m)
    if name and name[0] == 'p':
        return ('p', '')  # no team shown (before protocol 18 it fades out from 40 m)
    return tuple(name)


# Protocols before 18 hide the team name with a probability rising from 0 at 40 m to 1 at 60 m.
TEAM_FADE_V14 = (40.0, 60.0)


def hidden_team_allowed(x, y, team_fade):
    """One of two seen players shows its team, the other not: only where the draw decides (low
    quality gives no distance, so there any distance may be the reason)."""
    nums = [v for v in x[1:] if is_num(v)]
    if len(nums) < 2:
        return True
    return team_fade[0] <= float(nums[0]) <= team_fade[1]


def compare_see(a, b, team_fade=None):
    """Returns a problem string or None."""
    oa, ob = see_objects(a), see_objects(b)
    if team_fade is not None and len(oa) == len(ob):
        for i, (x, y) in enumerate(zip(oa, ob)):
            if x[0][:1] != ['p'] or y[0][:1] != ['p'] or (len(x[0]) == 1) == (len(y[0]) == 1):
                continue
            if not hidden_team_allowed(x, y, team_fade):
                return 'team %s vs %s' % (x[0], y[0])
            oa[i], ob[i] = [['p']] + x[1:], [['p']] + y[1:]
    if [obj_key(o) for o in oa] != [obj_key(o) for o in ob]:
        return 'objects %s vs %s' % ([' '.join(map(str, o[0])) for o in oa][:60],
                                     [' '.join(map(str, o[0])) for o in ob][:60])
    for x, y in zip(oa, ob):
        nx, ny = [v for v in x[1:] if is_num(v)], [v for v in y[1:] if is_num(v)]
        fx, fy = [v for v in x[1:] if not is_num(v)], [v for v in y[1:] if not is_num(v)]
        if nx[:2] != ny[:2] and not same_tree(nx[:2], ny[:2], 1e-9):
            return '%s: dist/dir %s vs %s' % (x[0], nx[:2], ny[:2])
        player = x[0][0] == 'p'
        if player:
            unum_x, unum_y = len(x[0]) >= 3, len(y[0]) >= 3
            if unum_x and unum_y:
                if x[0] != y[0]:
                    return 'name %s vs %s' % (x[0], y[0])
                # dchg dirchg body head are deterministic once the unum is shown
                if not same_tree(nx[2:6], ny[2:6], 1e-9):
                    return '%s: %s vs %s' % (x[0], nx, ny)
            if fx != fy:
                return '%s: flags %s vs %s' % (x[0], fx, fy)
            # pointing direction (after body/head or dist/dir) carries Gaussian noise: skip
        else:
            if len(nx) == 4 and len(ny) == 4 and not same_tree(nx[2:], ny[2:], 1e-9):
                return '%s: chg %s vs %s' % (x[0], nx[2:], ny[2:])
            if len(nx) != len(ny):
                d = float(nx[0])
                if not (20.0 <= d <= 40.0):
                    return '%s: fields %s vs %s (deterministic at %.1f m)' % (x[0], nx, ny, d)
    return None


def read_log(path):
    lines = []
    with open(path, encoding='latin-1') as f:
        for line in f:
            t, d, m = line.rstrip('\n').split('\t', 2)
            lines.append((int(t), d, m))
    return lines


KINDS = ('sense_body', 'fullstate', 'see', 'hear', 'see_global')


def kind(msg):
    m = re.match(r'^\((\w+)', msg)
    return m.group(1) if m else '?'


def classic_see(t, msg, version):
    """A see message of time 0 in a scenario of protocol < 18: on the classic timing it depends
    on a counter that runs since the connection (the recorder aligns it in the setup round)."""
    return version < 18 and t == 0 and msg.startswith('(see ')


def compare_log(rec_lines, our_lines, name, stats, problems, fullstate_tol, version=19):
    ra = [m for (t, d, m) in rec_lines if d == 'RECV' and not classic_see(t, m, version)]
    oa = [m for (t, d, m) in our_lines if d == 'RECV' and not classic_see(t, m, version)]
    n = min(len(ra), len(oa))
    bad = 0
    for i in range(n):
        a, b = ra[i], oa[i]
        k = kind(a)
        stats[k] = stats.get(k, 0) + 1
        if a == b:
            continue
        problem = None
        if kind(b) != k:
            problem = 'message %d: %s vs %s' % (i, a[:80], b[:80])
        elif k == 'see':
            ta, tb = parse(a), parse(b)
            problem = compare_see(ta, tb, TEAM_FADE_V14 if version < 18 else None) if ta and tb \
                else 'unparsable'
        elif k in ('fullstate', 'see_global'):
            if not same_tree(parse(a), parse(b), fullstate_tol):
                problem = '%s differs: %s | %s' % (k, a[:200], b[:200])
        else:
            if not same_tree(parse(a), parse(b), 0):
                problem = '%s differs: %s | %s' % (k, a[:200], b[:200])
        if problem:
            bad += 1
            stats['bad_' + k] = stats.get('bad_' + k, 0) + 1
            if bad <= 4:
                problems.append('%s %s' % (name, problem))
    if len(ra) != len(oa):
        problems.append('%s: %d recorded messages, %d ours' % (name, len(ra), len(oa)))
        bad += 1
    return bad


# ---- connection: the init burst --------------------------------------------------------------

_BURST = ('init', 'server_param', 'player_param', 'player_type')


def init_burst(lines):
    """The parameter messages at the top of a log (init reply, server_param, player_param,
    player_type), the three port numbers masked (each run has its own)."""
    burst = []
    for (_, d, m) in lines:
        if d != 'RECV':
            continue
        if kind(m) not in _BURST:
            break
        burst.append(re.sub(r'\(((?:olcoach_|coach_)?port) \d+\)', r'(\1 PORT)', m))
    return burst


def compare_init(rec_lines, our_lines, sync, ours_sync, name, problems):
    """What a client is told at connection depends on its protocol version: the same parameter
    messages, field by field, and (ok synch_see) before the recorded rounds or not."""
    rb, ob = init_burst(rec_lines), init_burst(our_lines)
    bad = 0
    if len(rb) != len(ob):
        problems.append('%s: init burst of %d messages recorded, %d ours' % (name, len(rb), len(ob)))
        bad += 1
    for a, b in zip(rb, ob):
        if a != b:
            bad += 1
            if bad > 2:
                continue
            ta, tb = parse(a), parse(b)
            names_a = [x[0] for x in ta[1:] if isinstance(x, list)] if ta else []
            names_b = [x[0] for x in tb[1:] if isinstance(x, list)] if tb else []
            extra = [n for n in names_b if n not in names_a]
            missing = [n for n in names_a if n not in names_b]
            problems.append('%s: %s differs (ours also %s, not %s): %s | %s' % (
                name, kind(a), extra[:6], missing[:6], a[:80], b[:80]))
    synch = [any(m == '(ok synch_see)' for (_, d, m) in ls[:n - 1] if d == 'RECV')
             for ls, n in ((rec_lines, sync), (our_lines, ours_sync))]
    if synch[0] != synch[1]:
        problems.append('%s: (ok synch_see) at connection: recorded %s, ours %s' % (name, synch[0], synch[1]))
        bad += 1
    return bad


def mask_hear(m):
    # the direction of a heard player depends on the noisy positions
    return re.sub(r'^\(hear (\d+) -?\d+ (our|opp)', r'(hear \1 DIR \2', m)


# a player hears `(hear TIME referee CALL)`, the trainer `(hear referee TIME CALL)`
_REFEREE = re.compile(r'^\(hear (?:(\d+) referee|referee (\d+)) (.*)\)$')


def is_referee(msg):
    return _REFEREE.match(msg) is not None


# sense_body fields that follow from the noisy motion: the rest (stamina, counts, view, neck,
# tackle and arm timers, focus, fouls) follows from the commands alone.
_NOISY_BODY_FIELDS = ('speed', 'collision', 'target')


def mask_noisy(tree):
    """The parse tree with every noise-dependent sense_body field replaced by a marker."""
    if not isinstance(tree, list):
        return tree
    if tree and tree[0] in _NOISY_BODY_FIELDS:
        return [tree[0], 'NOISY']
    return [mask_noisy(x) for x in tree]


def shape(tree):
    """Structure with every number masked (see_global: which objects, not where)."""
    if isinstance(tree, list):
        return [shape(x) for x in tree]
    return '#' if is_num(tree) else tree


def by_cycle(lines):
    """RECV messages per log cycle, in order, without the referee's calls."""
    out = {}
    for (t, d, m) in lines:
        if d == 'RECV' and not is_referee(m):
            out.setdefault(t, []).append(m)
    return out


def noisy_problem(a, b):
    """Why two same-cycle messages of a noisy run differ in what the noise cannot change."""
    k = kind(a)
    if kind(b) != k:
        return 'message kinds differ: %s | %s' % (a[:100], b[:100])
    if k == 'see':
        return None  # which objects are in view depends on the noisy positions
    if k == 'sense_body':
        ta, tb = parse(a), parse(b)
        if ta is None or tb is None or mask_noisy(ta) != mask_noisy(tb):
            return 'sense_body differs beyond speed / collision / arm target: %s | %s' % (a[:300], b[:300])
        return None
    if k == 'see_global':
        ta, tb = parse(a), parse(b)
        if ta is None or tb is None or shape(ta) != shape(tb):
            return 'see_global objects differ: %s | %s' % (a[:200], b[:200])
        return None
    if mask_hear(a) != mask_hear(b):
        return '%s | %s' % (a[:150], b[:150])
    return None


def compare_noisy_log(rec_lines, our_lines, name, problems):
    """Noisy scenarios, every cycle of the recording: the same messages in the same order
    (see periods, think, sense_body, hear delivery, replies), each compared in what does not
    depend on random draws (see noisy_problem). The referee's calls: compare_calls."""
    rec, our = by_cycle(rec_lines), by_cycle(our_lines)
    bad = 0
    for t in sorted(set(rec) | set(our)):
        ra, oa = rec.get(t, []), our.get(t, [])
        found = ['cycle %d: %d recorded messages, %d ours (%s | %s)' % (
            t, len(ra), len(oa), ' '.join(kind(m) for m in ra), ' '.join(kind(m) for m in oa))] \
            if len(ra) != len(oa) else []
        found += ['cycle %d: %s' % (t, p) for p in map(noisy_problem, ra, oa) if p]
        for p in found:
            bad += 1
            if bad <= 4:
                problems.append('%s %s' % (name, p))
    if bad > 4:
        problems.append('%s: %d differences in all' % (name, bad))
    return bad


def referee_calls(lines):
    """(time, call) of every referee message, the time the message carries."""
    out = []
    for (_, d, m) in lines:
        r = _REFEREE.match(m) if d == 'RECV' else None
        if r:
            out.append((int(r.group(1) or r.group(2)), r.group(3)))
    return out


def ball_placements(scn):
    """Steps whose trainer commands place the ball: they start a new, noise-free history."""
    return sorted(int(k) for k, cmds in scn.get('commands', {}).get('trainer', {}).items()
                  if any(c.startswith('(move (ball)') for c in cmds))


def segment(t, placements):
    return sum(1 for p in placements if p < t)


def ball_params(lines):
    """ball_rand, ball_decay, ball_size from the recorded (server_param ...) line."""
    text = next(m for (_, d, m) in lines if m.startswith('(server_param '))
    get = lambda name: float(re.search(r'\(%s ([-\d.e]+)\)' % name, text).group(1))
    return get('ball_rand'), get('ball_decay'), get('ball_size')


def marginal_segments(scn, params, sigmas=3.0):
    """Stretches between ball placements in which the noise decides whether the untouched
    ball leaves the pitch: where the noise-free ball stops (or is at the next placement)
    within `sigmas` standard deviations of the accumulated ball noise (rcssserver adds
    uniform +-ball_rand * speed to each velocity component every cycle) of the touch or goal
    line. There a drop_ball may be called or not, and the run still conforms."""
    rand, decay, size = params
    placements = ball_placements(scn)
    out = set()
    for i, step in enumerate(placements):
        cmd = next(c for c in scn['commands']['trainer'][str(step)] if c.startswith('(move (ball)'))
        nums = [float(v) for v in cmd[len('(move (ball)'):].strip(' )').split()]
        if len(nums) < 5:
            continue  # a ball at rest stays where it is put
        x, y, vx, vy = nums[0], nums[1], nums[3], nums[4]
        n = (placements[i + 1] if i + 1 < len(placements) else scn['steps']) - step
        speed = math.hypot(vx, vy)
        travel = (1 - decay ** n) / (1 - decay)
        var = sum((rand * speed * decay ** k) ** 2 / 3 * ((1 - decay ** (n - 1 - k)) / (1 - decay)) ** 2
                  for k in range(n))
        ex, ey = x + vx * travel, y + vy * travel
        past = max(abs(ex) - 52.5 - size, abs(ey) - 34.0 - size)  # > 0: out without noise
        if abs(past) < sigmas * math.sqrt(var):
            out.add(segment(step + 1, placements))
    return out


def episodes(events):
    """Events grouped from a call that stops play (drop_ball, kick_in_r, ...) to the play_on
    that resumes it: (time of the first event, [events])."""
    out = []
    for t, e in events:
        if out and out[-1][1][-1] != 'play_on':
            out[-1][1].append(e)
        else:
            out.append((t, [e]))
    return out


def compare_events(rec, our, what, placements, problems, marginal=frozenset()):
    """The same events (referee calls or play-mode changes) in the same order. A call that
    follows from the noisy ball (a slow ball crossing the line) may come some cycles earlier or
    later, but never in another stretch between two of the trainer's ball placements. What
    starts in a marginal stretch (marginal_segments) may differ, up to the play_on after it."""
    def decisive(events):
        return [(t, e) for t, e in episodes(events) if segment(t, placements) not in marginal]
    rec_d, our_d = decisive(rec), decisive(our)
    if [e for _, e in rec_d] != [e for _, e in our_d]:
        problems.append('%s differ: recorded %s | ours %s' % (what, rec_d[:12], our_d[:12]))
        return 1
    bad = 0
    for (tr, e), (to, _) in zip(rec_d, our_d):
        if segment(tr, placements) != segment(to, placements):
            bad += 1
            problems.append('%s: %s at %d recorded, %d ours (another ball placement)' % (what, e, tr, to))
    return bad


def shifted(rec, our):
    """Notes on events that came at another cycle than recorded (within the allowed stretch)."""
    return ['%s at %d recorded, %d ours' % (e, tr, to) for (tr, e), (to, _) in zip(rec, our) if tr != to]


def compare_noisy_calls(scn, rec_lines, our_lines, name, problems, notes, marginal):
    rec, our = referee_calls(rec_lines), referee_calls(our_lines)
    bad = compare_events(rec, our, name + ': referee calls', ball_placements(scn), problems, marginal)
    if not bad and rec != our:
        notes.append('%s: referee calls recorded %s | ours %s (noise-shifted or marginal)' % (
            name, ' '.join('%d:%s' % c for c in rec), ' '.join('%d:%s' % c for c in our)))
    return bad


def play_mode_changes(truth_path):
    out, prev = [], None
    for line in open(truth_path):
        j = json.loads(line)
        if j['playmode'] != prev:
            out.append((j['step'], j['playmode']))
            prev = j['playmode']
    return out


def compare_noisy_play_modes(scn, rec_path, our_path, problems, notes, marginal):
    rec, our = play_mode_changes(rec_path), play_mode_changes(our_path)
    n_rec, n_our = sum(1 for _ in open(rec_path)), sum(1 for _ in open(our_path))
    bad = 0
    if n_rec != n_our:
        problems.append('truth: %d recorded steps, %d ours' % (n_rec, n_our))
        bad += 1
    bad += compare_events(rec, our, 'play modes', ball_placements(scn), problems, marginal)
    if not bad and shifted(rec, our):
        notes.append('noise-shifted play modes: %s' % '; '.join(shifted(rec, our)))
    return bad


def free_port_triple(start):
    """First base port >= start whose base, base+1 and base+2 are free on loopback: other
    tests (and other servers) may run at the same time."""
    import socket
    for base in range(start, start + 2000, 3):
        socks = []
        try:
            for p in (base, base + 1, base + 2):
                s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                socks.append(s)
                s.bind(('127.0.0.1', p))
            return base
        except OSError:
            continue
        finally:
            for s in socks:
                s.close()
    return start


def run(args, scn_name, rcsstrace, base_port):
    scn_dir = scenario_dir(args.shared, scn_name)
    scn = json.load(open(os.path.join(scn_dir, 'scenario.json')))
    rmeta = json.load(open(os.path.join(scn_dir, 'meta.json')))
    out = os.path.join(args.out, scn_name)
    server = args.server
    phase = classic_see_phase(scn_dir, rmeta, int(scn.get('version', 19)))
    if phase is not None:
        server = phased_server(args.server, phase, args.out, scn_name)
    draw = penalty_draw(scn_dir, rmeta)
    if draw is not None:
        server = wrapped_server(server, ['--penalty-draw', draw], args.out, scn_name + '-penalties')
    spots = keepaway_spots(scn, scn_dir, rmeta, args.out, scn_name)
    if spots is not None:
        server = wrapped_server(server, ['--keepaway-spots', spots], args.out, scn_name + '-keepaway')
    meta = load_rcsstrace_ext().run_scenario(rcsstrace, scn, out, server, base_port)
    problems = list(meta.get('warnings', []))
    notes = []
    worst = Worst()
    cycles = 0
    noisy = scn.get('noise', 'off') != 'off'
    if not noisy:
        cycles = compare_truth(os.path.join(scn_dir, 'truth.jsonl'), os.path.join(out, 'truth.jsonl'),
                               worst, problems)
        compare_rcg_states(os.path.join(scn_dir, 'game.rcg'), os.path.join(out, 'game.rcg'), problems)
    else:
        cycles = len(open(os.path.join(out, 'truth.jsonl')).readlines())
    msg_bad = 0
    stats = {}
    marginal = set()
    if noisy:
        first_log = next(iter(rmeta['log_sync_line']))
        marginal = marginal_segments(scn, ball_params(read_log(os.path.join(scn_dir, first_log))))
        if marginal:
            notes.append('stretches after ball placements %s: whether the ball leaves the pitch '
                         'depends on the noise' % sorted(ball_placements(scn)[m - 1] for m in marginal))
    version = int(scn.get('version', 19))
    for logname, sync in rmeta['log_sync_line'].items():
        ours_sync = meta['sync_line'].get(logname)
        rec_all, mine_all = read_log(os.path.join(scn_dir, logname)), read_log(os.path.join(out, logname))
        msg_bad += compare_init(rec_all, mine_all, sync, ours_sync, logname, problems)
        rec, mine = rec_all[sync - 1:], mine_all[ours_sync - 1:]
        if noisy:
            msg_bad += compare_noisy_log(rec, mine, logname, problems)
            msg_bad += compare_noisy_calls(scn, rec, mine, logname, problems, notes, marginal)
        else:
            msg_bad += compare_log(rec, mine, logname, stats, problems, 1e-5, version)
    if noisy:
        msg_bad += compare_noisy_play_modes(scn, os.path.join(scn_dir, 'truth.jsonl'),
                                            os.path.join(out, 'truth.jsonl'), problems, notes, marginal)
    failed = bool(problems) or any(worst.v.get(k, 0) > TOL[k] for k in TOL) or worst.v.get('playmode', 0) or \
        worst.v.get('flags', 0)
    return {'name': scn_name, 'cycles': cycles, 'worst': worst, 'msg_bad': msg_bad, 'stats': stats,
            'problems': problems, 'failed': failed, 'noisy': noisy, 'notes': notes}


# rcssserver's classic visual ticks (every 37.5 ms of a 300 ms period) per step of the period,
# the first step at the period's start: a client seeing on every tick (narrow, low quality)
# gets this many see messages per cycle.
TICKS_PER_STEP = (3, 3, 2)


def classic_see_phase(scn_dir, rmeta, version):
    """Where in rcssserver's 300 ms period the recording's first step (time 1) fell: it depends
    on how many steps ran before kick-off (wall-clock). Read off a client that saw on every tick
    at times 1..3 (see counts 3,3,2 in some rotation); None for v18+ scenarios."""
    if version >= 18:
        return None
    for logname in rmeta['log_sync_line']:
        lines = read_log(os.path.join(scn_dir, logname))
        counts = [sum(1 for (_, d, m) in lines if d == 'RECV' and m.startswith('(see %d ' % t))
                  for t in (1, 2, 3)]
        n = len(TICKS_PER_STEP)
        fits = [k for k in range(n) if counts == [TICKS_PER_STEP[(k + i) % n] for i in range(3)]]
        if len(fits) == 1:
            return fits[0]
    raise SystemExit('%s: no client saw on every visual tick at times 1..3' % scn_dir)


def phased_server(server, phase, out, name):
    """The server told where the recording's first step fell in the visual-tick period."""
    path = os.path.join(out, 'fuzzball-server-%s' % name)
    with open(path, 'w') as f:
        f.write('#!/bin/sh\nexec "%s" --classic-see-phase %d "$@"\n' % (server, phase))
    os.chmod(path, 0o755)
    return path


def penalty_draw(scn_dir, rmeta):
    """The penalty shoot-out's goal and first taker as rcssserver drew them (from its clock-
    seeded generator): the referee's first penalty_onfield_X and penalty_setup_X, as 'X,Y';
    None without a shoot-out."""
    first_log = next(iter(rmeta['log_sync_line']))
    heard = [m.split()[-1].rstrip(')') for (_, d, m) in read_log(os.path.join(scn_dir, first_log))
             if d == 'RECV' and ' referee penalty_' in m]
    goal = next((h[-1] for h in heard if h.startswith('penalty_onfield_')), None)
    first = next((h[-1] for h in heard if h.startswith('penalty_setup_')), None)
    return '%s,%s' % (goal, first) if goal and first else None


def keepaway_spots(scn, scn_dir, rmeta, out, name):
    """Keepaway's reset spots as rcssserver drew them (from its clock-seeded generator): the
    players' positions in the recorded truth at the time of every `training Keepaway 1`, as a
    file for --keepaway-spots; None without keepaway."""
    if str(scn.get('server_params', {}).get('server::keepaway', 'false')).lower() not in ('true', '1', 'on'):
        return None
    first_log = next(iter(rmeta['log_sync_line']))
    times = {int(m.split()[1]) for (_, d, m) in read_log(os.path.join(scn_dir, first_log))
             if d == 'RECV' and m.startswith('(hear ') and ' referee training Keepaway' in m}
    path = os.path.join(out, 'keepaway-spots-%s.txt' % name)
    os.makedirs(out, exist_ok=True)
    with open(path, 'w') as f:
        for line in open(os.path.join(scn_dir, 'truth.jsonl')):
            row = json.loads(line)
            if row['time'] in times:
                times.discard(row['time'])  # the first row of that time: no stopped cycles here
                for p in row['players']:
                    f.write('%d %s %d %r %r\n' % (row['time'], p['side'], p['unum'], p['x'], p['y']))
    return path


def wrapped_server(server, extra, out, name):
    """The server started with `extra` arguments before the recording's parameters."""
    path = os.path.join(out, 'fuzzball-server-%s' % name)
    with open(path, 'w') as f:
        f.write('#!/bin/sh\nexec "%s" %s "$@"\n' % (server, ' '.join(extra)))
    os.chmod(path, 0o755)
    return path


def seeded_server(server, seed, out):
    """rcsstrace starts the server with the recording's parameters only: a wrapper adds the
    seed, so that the draws of a noisy run (and with them its result) are reproducible."""
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, 'fuzzball-server-seed%d' % seed)
    with open(path, 'w') as f:
        f.write('#!/bin/sh\nexec "%s" --seed %d "$@"\n' % (server, seed))
    os.chmod(path, 0o755)
    return path


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--server', required=True)
    ap.add_argument('--shared', default=os.environ.get('FUZZBALL_SHARED_DIR') or None)
    ap.add_argument('--port', type=int, default=17000)
    ap.add_argument('--out', default=None)
    ap.add_argument('--seed', type=int, default=1,
                    help="fuzzball-server's --seed: a noisy run is the same every time (-1: none)")
    ap.add_argument('scenarios', nargs='*')
    a = ap.parse_args()
    a.server = os.path.abspath(a.server)  # rcsstrace starts it in a temporary folder
    if not a.shared:
        a.shared = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared')
    traces = os.path.normpath(os.path.join(a.shared, 'rcss-traces'))
    if not os.path.isdir(traces):
        why = ('%s not found: the rcssserver recordings are not part of the repo; put the folder '
               'holding rcss-traces/ beside the checkout or set FUZZBALL_SHARED_DIR to it' % traces)
        if running_in_ci():
            print('FAIL: %s (CI: a missing folder is a failure, not a skip)' % why)
            return 1
        print('SKIP: ' + why)
        return SKIP
    if a.out is None:
        a.out = tempfile.mkdtemp(prefix='fuzzball-conformance-')
    names = a.scenarios or sorted(set(d for t in trace_dirs(a.shared) if os.path.isdir(t)
                                      for d in os.listdir(t)
                                      if os.path.isfile(os.path.join(t, d, 'scenario.json'))))
    rcsstrace = load_rcsstrace(a.shared)
    if a.seed >= 0:
        a.server = seeded_server(a.server, a.seed, a.out)
    results = []
    for i, n in enumerate(names):
        results.append(run(a, n, rcsstrace, free_port_triple(a.port + 10 * i)))
    hdr = '%-17s %6s %9s %9s %7s %8s %8s %8s %8s %5s %6s  %s' % (
        'scenario', 'cycles', 'pos', 'vel', 'angle', 'stamina', 'effort', 'recov', 'capacity', 'pm', 'msgbad', 'result')
    print(hdr)
    for r in results:
        w = r['worst'].v
        def f(k, fmt='%.2g'):
            return (fmt % w[k]) if k in w else '-'
        print('%-17s %6d %9s %9s %7s %8s %8s %8s %8s %5s %6d  %s' % (
            r['name'], r['cycles'], f('pos'), f('vel'), f('angle'), f('stamina'), f('effort'),
            f('recovery'), f('capacity'), f('playmode', '%d'), r['msg_bad'],
            ('FAIL' if r['failed'] else 'pass') + (' (noisy: message structure)' if r['noisy'] else '')))
    for r in results:
        for k, v in r['worst'].v.items():
            if k in TOL and v > TOL[k]:
                print('  %s: worst %s %.3g at %s' % (r['name'], k, v, r['worst'].where[k]))
        for p in r['problems'][:12]:
            print('  %s: %s' % (r['name'], p))
        for p in r['notes'][:3]:
            print('  %s: note: %s' % (r['name'], p[:200]))
    print('outputs in', a.out)
    return 1 if any(r['failed'] for r in results) else 0


if __name__ == '__main__':
    sys.exit(main())
