#!/usr/bin/env python3
"""Records a scenario of this folder with the real rcssserver 19 through rcsstrace (from
../shared/tools/rcsstrace), twice, and writes the recording beside its scenario.json:
client logs, game.rcg / game.rcl, truth.jsonl and meta.json (as in ../shared/rcss-traces),
with the determinism check of the second run.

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


def after_sync(path, line):
    with open(path) as f:
        return [l for l in f.readlines()[line - 1:] if '\t(see ' not in l]


def record(rcsstrace, server, name, port):
    d = os.path.join(HERE, name)
    scn = json.load(open(os.path.join(d, 'scenario.json')))
    tmp = tempfile.mkdtemp(prefix='record-' + name + '-')
    runs = []
    for i in range(2):
        out = os.path.join(tmp, str(i))
        runs.append((out, rcsstrace.run_scenario(scn, out, server, port)))  # same ports: same rcg
    (out, meta), (out2, meta2) = runs
    for m in (meta, meta2):
        if m['warnings']:
            raise SystemExit('%s: %s' % (name, m['warnings']))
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
    ap.add_argument('scenarios', nargs='+')
    a = ap.parse_args()
    rcsstrace = load_rcsstrace(a.shared)
    ok = True
    for i, n in enumerate(a.scenarios):
        ok &= record(rcsstrace, os.path.abspath(a.server), n, a.port + 40 * i)
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
