#!/usr/bin/env python3
"""What rcsstrace (../shared/tools/rcsstrace, read-only) cannot record, on top of it: online
coaches and players sent off. The round sequence is rcsstrace's (see
../shared/rcss-traces/README.md), with two additions a scenario asks for:

* `online_coaches`: [{"id": "coach_l", "side": "l"}, ...] connect after the trainer to the
  online-coach port (rcsstrace's base_port + 2) with `(init TEAM (version V))`, send
  `(eye on)` (in synch mode rcssserver sends an online coach `(think)` and waits for its
  `(done)` only while its eye is on) and take part in every round. Their commands
  (`commands.<id>`) go out after the trainer's and before the players', one datagram each,
  the recorder waiting for each reply; an error is recorded, not fatal (refused says are what
  such a scenario shows). Logged to coach_l.log / coach_r.log like any client.
* players sent off: rcssserver disables a player who gets a red card (his socket is closed,
  synch mode no longer waits for him) and sends him nothing more, so from the
  `(hear T referee red_card_S_N)` naming him on he is left out of the round barrier; his
  scripted commands are still sent (they go nowhere).

A scenario without online coaches is run by rcsstrace itself, unchanged.
"""
import json
import os
import re
import shutil
import tempfile
import time


def needs_ext(scn):
    return bool(scn.get('online_coaches')) or bool(scn.get('sent_off'))


def run_scenario(rcsstrace, scn, outdir, server, base_port):
    if not needs_ext(scn):
        return rcsstrace.run_scenario(scn, outdir, server, base_port)
    return Recorder(rcsstrace, scn, server, base_port).run(outdir)


def coach_log_name(c):
    return 'coach_%s.log' % c['side']


RED_CARD = re.compile(r'^\(hear \d+ referee red_card_([lr])_(\d+)\)$')


class Recorder:
    def __init__(self, rt, scn, server, base_port):
        self.rt, self.scn, self.server = rt, scn, server
        self.base_port = base_port if base_port is not None else rt.pick_ports()
        self.clients, self.players, self.coaches = [], {}, {}
        self.trainer = None
        self.sess = rt.Session(self.clients)
        self.warnings, self.truth = [], []
        self.sent_off = {}  # player id -> step he was sent off in

    # ---- connection ----------------------------------------------------------------------

    def connect_players(self):
        rt, teams = self.rt, self.scn.get('teams', {'l': 'TeamL', 'r': 'TeamR'})
        for p in self.scn['players']:
            c = rt.Client(p['id'], 'player', self.base_port, rt.client_log_name(p))
            self.sess.add(c)
            c.send('(init %s (version %s)%s)' % (teams[p['side']], self.scn.get('version', 19),
                                                  ' (goalie)' if p.get('goalie') else ''))
            self.sess.wait_until(lambda: c.init_reply is not None, 5, 'init reply of ' + p['id'])
            if not c.init_reply.startswith('(init %s %d ' % (p['side'], p['unum'])):
                raise rt.HarnessError('unexpected init reply for %s: %s' % (p['id'], c.init_reply))
            c.side, c.unum = p['side'], p['unum']
            c.active = True
            self.players[p['id']] = c

    def connect_trainer(self):
        rt = self.rt
        t = rt.Client('trainer', 'trainer', self.base_port + 1, 'trainer.log')
        self.trainer = t
        self.sess.add(t)
        t.send('(init (version %s))' % self.scn.get('version', 19))
        self.sess.wait_until(lambda: t.init_reply is not None, 5, 'trainer init')
        if not t.init_reply.startswith('(init ok'):
            raise rt.HarnessError('trainer init failed: ' + t.init_reply)
        self.eye_on(t, 'trainer')
        if self.scn.get('trainer', {}).get('ear'):
            n0 = t.replies
            t.send('(ear on)')
            self.sess.wait_until(lambda: t.replies > n0, 5, 'trainer ear on')

    def connect_coaches(self):
        rt, teams = self.rt, self.scn.get('teams', {'l': 'TeamL', 'r': 'TeamR'})
        for spec in self.scn.get('online_coaches', []):
            c = rt.Client(spec['id'], 'coach', self.base_port + 2, coach_log_name(spec))
            self.sess.add(c)
            c.send('(init %s (version %s))' % (teams[spec['side']], self.scn.get('version', 19)))
            self.sess.wait_until(lambda: c.init_reply is not None, 5, 'init reply of ' + spec['id'])
            if not c.init_reply.startswith('(init %s ' % spec['side']):
                raise rt.HarnessError('online coach init failed: ' + c.init_reply)
            self.eye_on(c, spec['id'])
            self.coaches[spec['id']] = c

    def eye_on(self, c, what):
        c.send('(eye on)')
        self.sess.wait_until(lambda: c.eye_ok, 5, what + ' eye on')
        c.active = True

    def connect(self):
        self.connect_players()
        self.connect_trainer()
        self.connect_coaches()
        # a round or two with everyone answering at once, then lock-step
        t0 = self.trainer.thinks_seen
        self.sess.wait_until(lambda: self.trainer.thinks_seen > t0 + 1, 10, 'trainer think')
        self.sess.drain()
        self.sess.immediate = False
        for c in self.clients:
            c.pending_think = 0

    # ---- rounds --------------------------------------------------------------------------

    def check_sent_off(self, step):
        for pid, c in self.players.items():
            if pid in self.sent_off:
                continue
            if any(RED_CARD.match(m) and RED_CARD.match(m).groups() == (c.side, str(c.unum))
                   for (_, d, m) in c.lines if d == 'RECV'):
                self.sent_off[pid] = step

    def waited_for(self):
        return [c for c in self.clients if c.active and c.cid not in self.sent_off]

    def barrier(self, strict, what, step=None):
        end = time.monotonic() + (5.0 if strict else 1.5)
        while True:
            self.check_sent_off(step)
            if all(c.pending_think > 0 for c in self.waited_for()):
                break
            left = end - time.monotonic()
            if left <= 0:
                if strict:
                    raise self.rt.HarnessError('round barrier timeout (%s)' % what)
                return False
            self.sess.pump(min(left, 0.05))
        self.sess.drain()
        multi = [c.cid for c in self.waited_for() if c.pending_think > 1]
        if multi and strict:
            self.warnings.append('%s: clients with >1 pending think: %s' % (what, multi))
        return not multi

    def finish_round(self):
        for c in self.clients:
            if c.active and c.pending_think > 0:
                c.pending_think = 0
                c.send('(done)')

    def align(self):
        clean, tries = 0, 0
        while clean < 2:
            tries += 1
            if tries > 30:
                raise self.rt.HarnessError('could not align rounds')
            clean = clean + 1 if self.barrier(False, 'align') else 0
            self.finish_round()

    def replied(self, c, cmds, what, fatal):
        n0, l0 = c.replies, len(c.lines)
        for cmd in cmds:
            c.send(cmd)
        self.sess.wait_until(lambda: c.replies >= n0 + len(cmds), 5, '%s replies (%s)' % (c.cid, what))
        self.sess.drain()
        bad = [m for (_, d, m) in c.lines[l0:]
               if d == 'RECV' and (m.startswith('(error') or m.startswith('(warning'))]
        if bad and fatal:
            raise self.rt.HarnessError('trainer command failed at %s: %s (cmds %s)' % (what, bad, cmds))

    def player_cmds(self, cmds_of):
        sent = False
        for p in self.scn['players']:
            for cmd in cmds_of(p['id']):
                self.players[p['id']].send(cmd)
                sent = True
        if sent:
            # immediate replies (errors etc.) arrive before (done)
            end = time.monotonic() + 0.005
            while time.monotonic() < end:
                self.sess.pump(0.001)
            self.sess.drain()

    def round(self, trainer, coach_cmds, cmds_of, what):
        if trainer:
            self.replied(self.trainer, trainer, what, True)
        for cid, c in self.coaches.items():
            cmds = coach_cmds(cid)
            if cmds:
                self.replied(c, cmds, what, False)
        self.player_cmds(cmds_of)
        self.finish_round()

    def view_sync_and_setup(self):
        self.barrier(True, 'view-sync')
        for c in self.clients:
            idx = max(i for i, (_, d, m) in enumerate(c.lines) if d == 'RECV' and m == '(think)')
            c.sync_line = idx + 1  # 1-based line number in the written log
        self.round([], lambda cid: [], lambda pid: ['(change_view narrow)'], 'view-sync')
        self.barrier(True, 'setup')
        setup = self.scn.get('setup', {})
        self.round(setup.get('trainer', []), lambda cid: setup.get('coaches', {}).get(cid, []),
                   lambda pid: ['(change_view normal)'] + setup.get('players', {}).get(pid, []), 'setup')

    def steps(self):
        rt, commands = self.rt, self.scn.get('commands', {})
        truth_id = self.scn.get('truth_player')
        n_steps = int(self.scn['steps'])
        for k in range(0, n_steps + 1):
            self.barrier(True, 'step %d' % k, k)
            tc = self.players[truth_id] if truth_id else None
            if tc is not None:
                if tc.last_fullstate is None:
                    raise rt.HarnessError('no fullstate for step %d' % k)
                self.truth.append(rt.order_truth(rt.truth_from_fullstate(tc.last_fullstate, k)))
                tc.last_fullstate = None
            if k == n_steps:
                break
            trainer = (self.scn.get('start', []) if k == 0 else []) + rt.cmds_at(commands.get('trainer'), k)
            self.round(trainer, lambda cid: rt.cmds_at(commands.get(cid), k),
                       lambda pid: rt.cmds_at(commands.get(pid), k), 'step %d' % k)

    # ---- the whole run -------------------------------------------------------------------

    def run(self, outdir):
        rt = self.rt
        os.makedirs(rt.WORK_ROOT, exist_ok=True)
        workdir = tempfile.mkdtemp(prefix='run-', dir=rt.WORK_ROOT)
        params = rt.server_param_list(self.scn, self.base_port)
        proc = rt.start_server(self.server, params, workdir, self.base_port)
        meta = {'scenario': self.scn['name'], 'base_port': self.base_port,
                'server_args': ['%s=%s' % kv for kv in params]}
        try:
            self.connect()
            self.align()
            meta['connect_rounds_trainer'] = self.trainer.thinks_seen
            self.view_sync_and_setup()
            self.steps()
            meta['final_time'] = max(c.time for c in self.clients)
        finally:
            rt.stop_server(proc)
            for c in self.clients:
                c.close()
        self.write(outdir, workdir, meta)
        shutil.rmtree(workdir, ignore_errors=True)
        return meta

    def write(self, outdir, workdir, meta):
        rt = self.rt
        os.makedirs(outdir, exist_ok=True)
        for c in self.clients:
            c.write_log(os.path.join(outdir, c.logname))
        for ext in ('rcg', 'rcl'):
            src = os.path.join(workdir, 'game.' + ext)
            if os.path.exists(src):
                shutil.copyfile(src, os.path.join(outdir, 'game.' + ext))
            else:
                self.warnings.append('missing game.' + ext)
        truth = self.truth
        if self.scn.get('truth_player') is None:
            truth = [rt.order_truth(r) for r in rt.truth_from_rcg(os.path.join(workdir, 'game.rcg'))]
        with open(os.path.join(outdir, 'truth.jsonl'), 'w') as f:
            for rec in truth:
                f.write(json.dumps(rec, separators=(',', ':')) + '\n')
        with open(os.path.join(outdir, 'scenario.json'), 'w') as f:
            json.dump(self.scn, f, indent=1, sort_keys=False)
            f.write('\n')
        meta['warnings'] = self.warnings
        meta['sync_line'] = {c.logname: getattr(c, 'sync_line', None) for c in self.clients}
        meta['steps'] = int(self.scn['steps'])
        meta['sent_off'] = self.sent_off
        meta['server_stdout'] = open(os.path.join(workdir, 'server.out'), encoding='latin-1').read()
