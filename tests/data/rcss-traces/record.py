#!/usr/bin/env python3
"""Records a scenario of this folder with the real rcssserver 19 through rcsstrace (from
../shared/tools/rcsstrace), twice, and writes the recording beside its scenario.json:
client logs, game.rcg / game.rcl, truth.jsonl and meta.json (as in ../shared/rcss-traces),
with the determinism check of the second run. A scenario whose script fits only one outcome
of rcssserver's clock-seeded draws (`draws` in scenario.json) is run until two runs drew it.

    python3 tests/data/rcss-traces/record.py --server PATH/TO/rcssserver SCENARIO [...]
"""
import argparse
import filecmp
import json
import os
import re
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def load_rcsstrace(shared):
    sys.path.insert(0, os.path.join(shared, 'tools', 'rcsstrace'))
    import rcsstrace  # noqa: E402
    return rcsstrace


def run_scenario(rcsstrace, scn, out, server, port):
    # online coaches and sent-off players need the project's additions (rcsstrace_ext.py)
    sys.path.insert(0, HERE)
    import rcsstrace_ext  # noqa: E402
    return rcsstrace_ext.run_scenario(rcsstrace, scn, out, server, port)


def after_sync(path, line):
    with open(path) as f:
        return [l for l in f.readlines()[line - 1:] if '\t(see ' not in l]


def drew(scn, out):
    """Whether a run drew what the scenario is scripted for: rcssserver 19 seeds its generator
    from the clock (server::random_seed cannot be set), so draws such as the penalty shoot-out's
    goal and first taker differ between runs; `draws` names the lines of a client log that
    show them."""
    want = scn.get('draws')
    if not want:
        return True
    with open(os.path.join(out, want['log'])) as f:
        got = [l.rstrip('\n') for l in f if any(w in l for w in want['lines'])]
    return [l.split('\t')[-1] for l in got[:len(want['lines'])]] == want['lines']


def placed_at_random_same(out, out2, meta, meta2):
    """The determinism check of a scenario in which rcssserver places players at random (its
    generator is seeded from the clock; keepaway's resets): truth.jsonl without the players'
    positions and velocities, and every client's hear messages (the referee's calls among
    them), must agree."""
    def truth(d):
        rows = [json.loads(l) for l in open(os.path.join(d, 'truth.jsonl'))]
        for r in rows:
            for p in r['players']:
                for k in ('x', 'y', 'vx', 'vy'):
                    p.pop(k, None)
        return rows

    def heard(d, log, line):
        return [l for l in after_sync(os.path.join(d, log), line) if '\t(hear ' in l]
    same = {'truth.jsonl (no player positions)': truth(out) == truth(out2)}
    for log, line in meta['sync_line'].items():
        same[log + ' (hear)'] = heard(out, log, line) == heard(out2, log, meta2['sync_line'][log])
    return same


def record(rcsstrace, server, name, port, tries):
    d = os.path.join(HERE, name)
    scn = json.load(open(os.path.join(d, 'scenario.json')))
    tmp = tempfile.mkdtemp(prefix='record-' + name + '-')
    runs = []
    for i in range(tries):
        out = os.path.join(tmp, str(i))
        meta = run_scenario(rcsstrace, scn, out, server, port)  # same ports: same rcg
        if drew(scn, out):
            runs.append((out, meta))
        if len(runs) == 2:
            break
    if len(runs) < 2:
        raise SystemExit('%s: %d of %d runs drew %s' % (name, len(runs), tries, scn['draws']['lines']))
    (out, meta), (out2, meta2) = runs
    for m in (meta, meta2):
        if m['warnings']:
            raise SystemExit('%s: %s' % (name, m['warnings']))
    if scn.get('random_player_placement'):
        same = placed_at_random_same(out, out2, meta, meta2)
    else:
        same = {
            'truth.jsonl': filecmp.cmp(os.path.join(out, 'truth.jsonl'), os.path.join(out2, 'truth.jsonl'),
                                       shallow=False),
            'game.rcg': filecmp.cmp(os.path.join(out, 'game.rcg'), os.path.join(out2, 'game.rcg'), shallow=False),
        }
        for log, line in meta['sync_line'].items():
            same[log + ' (no see)'] = after_sync(os.path.join(out, log), line) == \
                after_sync(os.path.join(out2, log), meta2['sync_line'][log])
    banner = re.search(r'rcssserver-[0-9.]+', meta['server_stdout'])
    for f in os.listdir(out):
        if f != 'scenario.json':
            shutil.copyfile(os.path.join(out, f), os.path.join(d, f))
    truth = [json.loads(l) for l in open(os.path.join(out, 'truth.jsonl'))]
    params = [a for a in meta['server_args'] if not re.match(r'server::(port|coach_port|olcoach_port)=', a)]
    rmeta = {
        'scenario': name,
        'server_version': banner.group(0) if banner else 'unknown',
        'server_args': params,
        'steps': meta['steps'],
        'final_server_time': truth[-1]['time'] if truth else None,
        'log_sync_line': meta['sync_line'],
        'determinism_second_run': same,
    }
    if scn.get('draws'):
        rmeta['runs_until_two_drew_the_script'] = i + 1
    with open(os.path.join(d, 'meta.json'), 'w') as f:
        json.dump(rmeta, f, indent=1)
        f.write('\n')
    shutil.rmtree(tmp, ignore_errors=True)
    print(name, 'recorded;', 'deterministic' if all(same.values()) else 'NOT deterministic: %s' % same)
    return all(same.values())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--server', required=True)
    ap.add_argument('--shared', default=os.environ.get('FUZZBALL_SHARED_DIR') or
                    os.path.join(HERE, '..', '..', '..', '..', 'shared'))
    ap.add_argument('--port', type=int, default=16600)
    ap.add_argument('--tries', type=int, default=40,
                    help='runs at most, for a scenario with draws, until two drew what it is scripted for')
    ap.add_argument('scenarios', nargs='+')
    a = ap.parse_args()
    rcsstrace = load_rcsstrace(a.shared)
    ok = True
    for i, n in enumerate(a.scenarios):
        ok &= record(rcsstrace, os.path.abspath(a.server), n, a.port + 40 * i, a.tries)
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
