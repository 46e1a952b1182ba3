#!/usr/bin/env python3
"""The fuzzball-server binary from outside, as a user starts it.

  server_cli_test.py --server BIN unknown-option
      an unknown server:: (or player::) option, or a --keepaway-spots file with a bad line,
      exits 2 and names the option (the file and line), before any port is opened or log is
      written;
  server_cli_test.py --server BIN signal INT|TERM
      a running server (logging, not dated, not fixed names: incomplete.rcg / .rcl while it
      runs) closes its logs on SIGINT / SIGTERM: it exits 0, the incomplete files are gone
      and the renamed ones are complete (the game log ends with its (result ...) line).
Exits 0 when the behaviour is right, 1 with the reason otherwise.
"""
import argparse
import glob
import os
import signal
import subprocess
import sys
import tempfile
import time

from conformance import free_port_triple  # this folder: other tests use UDP ports too


def fail(why):
    print('FAIL: ' + why)
    return 1


def unknown_option(server):
    with tempfile.TemporaryDirectory(prefix='fuzzball-cli-') as cwd:
        for arg, name in (('server::no_such_option=1', 'no_such_option'),
                          ('player::no_such_player_option=1', 'no_such_player_option')):
            r = subprocess.run([server, arg], cwd=cwd, capture_output=True, text=True, timeout=30)
            if r.returncode != 2:
                return fail('%s: exit %d, expected 2\n%s%s' % (arg, r.returncode, r.stdout, r.stderr))
            if name not in r.stderr:
                return fail('%s: the error does not name the option: %r' % (arg, r.stderr))
            if os.listdir(cwd):
                return fail('%s: wrote %s before rejecting the option' % (arg, os.listdir(cwd)))
            print('ok: %s -> exit 2: %s' % (arg, r.stderr.strip()))
        # A keepaway spots file with a bad second line: exit 2 naming the file and the line.
        spots = os.path.join(cwd, 'spots.txt')
        with open(spots, 'w') as f:
            f.write('10 l 1 -6 -6\n10 x 2 -5 -5\n')
        r = subprocess.run([server, '--keepaway-spots', spots], cwd=cwd, capture_output=True,
                           text=True, timeout=30)
        if r.returncode != 2 or 'spots.txt:2:' not in r.stderr:
            return fail('--keepaway-spots with a bad line 2: exit %d, %r' % (r.returncode, r.stderr))
        if sorted(os.listdir(cwd)) != ['spots.txt']:
            return fail('--keepaway-spots: wrote %s before rejecting the file' % os.listdir(cwd))
        print('ok: --keepaway-spots bad line -> exit 2: %s' % r.stderr.strip())
    return 0


def wait_for(predicate, seconds):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.05)
    return predicate()


def check_logs(logs):
    """Problem text or None: the renamed logs are there and complete."""
    left = sorted(os.path.basename(p) for p in glob.glob(os.path.join(logs, 'incomplete.*')))
    if left:
        return 'still named incomplete: %s' % left
    rcg = glob.glob(os.path.join(logs, '*.rcg'))
    rcl = glob.glob(os.path.join(logs, '*.rcl'))
    if len(rcg) != 1 or len(rcl) != 1:
        return 'expected one .rcg and one .rcl, found %s' % sorted(os.listdir(logs))
    lines = open(rcg[0], encoding='latin-1').read().splitlines()
    if not lines or not lines[0].startswith('ULG'):
        return '%s: no ULG header' % rcg[0]
    if not any(l.startswith('(msg ') and '(result ' in l for l in lines[-3:]):
        return '%s does not end with its (result ...) line: %s' % (rcg[0], lines[-3:])
    print('ok: logs %s, %s (%d lines)' % (os.path.basename(rcg[0]), os.path.basename(rcl[0]), len(lines)))
    return None


def stop_by_signal(server, signame):
    sig = getattr(signal, 'SIG' + signame)
    with tempfile.TemporaryDirectory(prefix='fuzzball-cli-') as cwd:
        logs = os.path.join(cwd, 'logs')
        base = free_port_triple(20000 + os.getpid() % 20000)
        args = [server, '--seed', '1', '--bind', '127.0.0.1',
                'server::port=%d' % base, 'server::coach_port=%d' % (base + 1),
                'server::olcoach_port=%d' % (base + 2),
                'server::game_logging=1', 'server::text_logging=1',
                'server::game_log_dir=' + logs, 'server::text_log_dir=' + logs,
                'server::game_log_dated=0', 'server::text_log_dated=0',
                'server::game_log_fixed=0', 'server::text_log_fixed=0']
        proc = subprocess.Popen(args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        try:
            running = os.path.join(logs, 'incomplete.rcg')
            if not wait_for(lambda: os.path.exists(running) or proc.poll() is not None, 20):
                return fail('no %s after 20 s' % running)
            if proc.poll() is not None:
                return fail('the server exited early (%d): %s' % (proc.returncode, proc.stdout.read()))
            time.sleep(0.5)  # a few cycles into the game
            proc.send_signal(sig)
            try:
                out, _ = proc.communicate(timeout=20)
            except subprocess.TimeoutExpired:
                return fail('still running 20 s after SIG%s' % signame)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
        if proc.returncode != 0:
            return fail('SIG%s: exit %d, expected 0\n%s' % (signame, proc.returncode, out))
        problem = check_logs(logs)
        if problem:
            return fail('SIG%s: %s\n%s' % (signame, problem, out))
        print('ok: SIG%s -> exit 0' % signame)
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--server', required=True)
    ap.add_argument('case', choices=('unknown-option', 'signal'))
    ap.add_argument('signal', nargs='?', choices=('INT', 'TERM'))
    a = ap.parse_args()
    server = os.path.abspath(a.server)
    if a.case == 'unknown-option':
        return unknown_option(server)
    if not a.signal:
        ap.error('signal needs INT or TERM')
    return stop_by_signal(server, a.signal)


if __name__ == '__main__':
    sys.exit(main())
