#!/usr/bin/env python3
"""Writes the scenario.json of the recordings kept in this folder (see README.md).

    python3 tests/data/rcss-traces/make_scenarios.py        # rewrites */scenario.json

Each scenario is a list of trials; a trial is a step number, the trainer's set-up at that step
and the players' commands at later steps (relative to the trial's step).
"""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
TEAMS = {'l': 'TeamL', 'r': 'TeamR'}


def pmove(side, unum, x, y, body=0, vx=0, vy=0):
    return '(move (player %s %d) %g %g %g %g %g)' % (TEAMS[side], unum, x, y, body, vx, vy)


def bmove(x, y, vx=0, vy=0):
    return '(move (ball) %g %g 0 %g %g)' % (x, y, vx, vy)


def player(pid, goalie=False):
    return {'id': pid, 'side': pid[0], 'unum': int(pid[1:]), 'goalie': goalie}


def scenario(name, description, players, steps, trials, setup_trainer):
    commands = {'trainer': {}}
    for p in players:
        commands[p['id']] = {}
    for k0, trainer, cmds in trials:
        if trainer:
            commands['trainer'].setdefault(str(k0), []).extend(trainer)
        for pid, table in cmds.items():
            for dk, cs in table.items():
                k = k0 + dk
                assert 0 <= k < steps, (name, k)
                commands[pid].setdefault(str(k), []).extend(cs)
    return {
        'name': name, 'description': description, 'noise': 'off', 'version': 19,
        'teams': TEAMS, 'players': players, 'truth_player': players[0]['id'],
        'trainer': {'ear': False},
        'setup': {'trainer': ['(change_mode play_on)'] + setup_trainer, 'players': {}},
        'start': [], 'steps': steps,
        'commands': {k: v for k, v in commands.items() if v},
    }


def repeat(cmd, first, last):
    return {k: [cmd] for k in range(first, last + 1)}


# ---- player-player collisions -------------------------------------------------------------

PARK = {('l', 2): (-30, 30), ('r', 1): (30, 30)}


def park(*keep):
    return [pmove(s, u, x, y) for (s, u), (x, y) in PARK.items() if (s, u) not in keep]


def collisions():
    trials = [
        # head-on from rest, both dashing: end positions 0.14 m apart after the first step
        (0, [bmove(0, -30), pmove('l', 1, -10, -20, 0), pmove('r', 1, -8.7, -19.9, 180)] + park(('r', 1)),
         {'l1': repeat('(dash 100)', 0, 5), 'r1': repeat('(dash 100)', 0, 5)}),
        # head-on with trainer speeds 1.0, 0.2 m apart sideways, no dash
        (20, [bmove(10, -30), pmove('l', 1, 0, -20, 0, 1.0, 0), pmove('r', 1, 2.5, -19.8, 180, -1.0, 0)]
         + park(('r', 1)), {}),
        # at right angles: l1 running down (+y) into r1 standing beside its path
        (40, [bmove(20, -30), pmove('l', 1, 10, -20, 90, 0, 0.8), pmove('r', 1, 10.3, -19, 0)]
         + park(('r', 1)), {}),
        # at 45 degrees, dashing from rest into a standing opponent
        (60, [bmove(30, -30), pmove('l', 1, 20, -20, 45), pmove('r', 1, 22, -18.1, 0)] + park(('r', 1)),
         {'l1': repeat('(dash 100)', 0, 7)}),
        # into a teammate from behind, both dashing the same way (100 and 30)
        (80, [bmove(-10, 30), pmove('l', 1, -20, 0, 0), pmove('l', 2, -18.5, 0.1, 0)] + park(('l', 2)),
         {'l1': repeat('(dash 100)', 0, 7), 'l2': repeat('(dash 30)', 0, 7)}),
        # glancing: 0.57 m apart at the end of the first step
        (100, [bmove(0, 30), pmove('l', 1, -5, 10, 0, 0.9, 0), pmove('r', 1, -4, 10.4, 180, -0.5, 0)]
         + park(('r', 1)), {}),
        # three players meeting (several resolution passes)
        (120, [bmove(10, 30), pmove('l', 1, 5, 10, 0, 0.8, 0), pmove('r', 1, 6.2, 10.05, 180, -0.6, 0),
               pmove('l', 2, 5.7, 10.5, -90, 0, -0.5)], {}),
        # diagonal head-on at nearly full speed, then both keep dashing into each other
        (140, [bmove(20, 30), pmove('l', 1, 15, 10, 30, 0.9, 0.52), pmove('r', 1, 17, 11.3, -150, -0.9, -0.52)]
         + park(('r', 1)),
         {'l1': repeat('(dash 100)', 1, 6), 'r1': repeat('(dash 100)', 1, 6)}),
        # a slow one: dash 20 from rest into a player 0.7 m ahead
        (160, [bmove(30, 30), pmove('l', 1, -20, -10, 0), pmove('r', 1, -19.3, -10.2, 0)] + park(('r', 1)),
         {'l1': repeat('(dash 20)', 0, 9)}),
        # the trainer puts r1 0.34 m from l1 (both are pushed apart at once, velocities * -0.1),
        # then l1 dashes on
        (180, [bmove(-30, -30), pmove('l', 1, 0, 20, 0, 0.5, 0), pmove('r', 1, 0.34, 20.05, 180, -0.4, 0)]
         + park(('r', 1)), {'l1': repeat('(dash 60)', 1, 4)}),
        # a trainer move without a velocity keeps the player's own (x y, and x y body)
        (190, [bmove(-20, -30), pmove('l', 1, 0, 25, 0, 0.8, 0), pmove('r', 1, 30, 30, 180)],
         {}),
        (191, ['(move (player TeamL 1) 5 25)'], {}),
        (193, ['(move (player TeamL 1) 10 25 90)'], {}),
        # the trainer puts l1 onto the ball in play_on: both pushed apart
        (200, [bmove(10, 28), pmove('l', 1, 10.2, 28.05, 0)], {}),
    ]
    return scenario(
        'player_collisions',
        'Player-player collisions, noise off, one trial every 20 steps (trainer set-up at the '
        'trial step, dashes from the same step): head-on from rest dashing (l1 vs r1); head-on at '
        'trainer speed 1.0 with a 0.2 m offset; at right angles (0.8 m/cycle into a standing player); '
        'at 45 degrees dashing from rest; into a teammate from behind (dash 100 vs 30); glancing '
        '(0.57 m apart after one step); three players meeting; diagonal head-on near full speed, '
        'both dashing on; dash 20 into a player 0.7 m ahead; the trainer placing r1 0.34 m from a '
        'moving l1 (both pushed apart at once, velocities reversed); trainer moves without a '
        'velocity (x y, x y body) of a moving player; the trainer placing l1 onto the ball. The '
        'ball is moved out of the way every trial (no ball-stuck drop).',
        [player('l1'), player('l2'), player('r1')], 215, trials,
        [bmove(0, -30), pmove('l', 1, -10, -20, 0), pmove('l', 2, -30, 30), pmove('r', 1, 30, 30, 180)])


# ---- player-post collisions ---------------------------------------------------------------

def posts():
    trials = [
        # straight into the right team's upper post (52.5, -7.01) from 2 m
        (0, [bmove(0, 20), pmove('l', 1, 50.5, -7.01, 0), pmove('r', 1, -30, 30, 180)],
         {'l1': repeat('(dash 100)', 0, 7)}),
        # at 60 degrees toward the lower post
        (20, [bmove(5, 20), pmove('l', 1, 51.5, 5.3, 60)], {'l1': repeat('(dash 100)', 0, 7)}),
        # trainer speed 1.0 passing 0.25 m beside the post centre
        (40, [bmove(10, 20), pmove('l', 1, 50.5, 7.26, 0, 1.0, 0)], {}),
        # from behind the goal line back into the field, into the post
        (60, [bmove(15, 20), pmove('l', 1, 55, -7.0, 180)], {'l1': repeat('(dash 100)', 0, 9)}),
        # the right team's player into the left team's post (-52.5, 7.01), sideways offset 0.1
        (80, [bmove(20, 20), pmove('l', 1, 30, 30, 0), pmove('r', 1, -50.5, 7.11, 180)],
         {'r1': repeat('(dash 100)', 0, 7)}),
    ]
    return scenario(
        'post_collision',
        'Player-goal-post collisions, noise off, one trial every 20 steps: l1 dashes straight into '
        'the post at (52.5,-7.01) from 2 m; at 60 degrees into (52.5,7.01); passes at trainer speed '
        '1.0 0.25 m beside the post centre; dashes from behind the goal line into the post; r1 '
        'dashes into (-52.5,7.01) with a 0.1 m offset.',
        [player('l1'), player('r1')], 100, trials,
        [bmove(0, 20), pmove('l', 1, 50.5, -7.01, 0), pmove('r', 1, -30, 30, 180)])


# ---- referee: kick-in, goal kick, goal and kick-off, offside and its free kick ------------

def referee():
    trials = [
        # kick-in: l1 kicks over the lower touch line; r2 is moved beside the ball and kicks it in
        (0, [bmove(0, 30), pmove('l', 1, -0.5, 30, 90), pmove('l', 2, -20, 0), pmove('l', 3, -30, -10),
             pmove('r', 1, 50, 0, 180), pmove('r', 2, 20, 0, 180), pmove('r', 3, 25, -10, 180)],
         {'l1': {1: ['(kick 40 0)']}}),
        (15, [pmove('r', 2, 0, 34.6, -90)], {'r2': {1: ['(kick 40 0)']}}),
        # goal line: l1 kicks over the right goal line beside the goal -> goal_kick_r, taken by the
        # goalie r1 (moved beside the goal-area corner), play_on once the ball leaves the area
        (30, [bmove(45, 20), pmove('l', 1, 44.5, 20, 0), pmove('r', 2, 20, 0, 180)],
         {'l1': {1: ['(kick 60 0)']}}),
        (45, [pmove('r', 1, 47.6, 9.16, 180)], {'r1': {1: ['(kick 100 0)']}}),
        # goal: l1 shoots into the right goal -> goal_l (50 cycles), kick_off_r, r2 kicks off
        (70, [bmove(40, 0), pmove('l', 1, 39.5, 0, 0), pmove('r', 1, 48, -15, 180)],
         {'l1': {1: ['(kick 100 0)']}}),
        (135, [pmove('r', 2, 0.5, 0, 180)], {'r2': {1: ['(kick 30 0)']}}),
        # offside: l2 stands beyond the second-last defender (r2); l1's pass reaches it
        (150, [bmove(20, 0), pmove('l', 1, 19.5, 0, 0), pmove('l', 2, 35, 3, 180), pmove('l', 3, 0, 20),
               pmove('r', 1, 50, 0, 180), pmove('r', 2, 30, -5, 180), pmove('r', 3, 10, -20, 180)],
         {'l1': {1: ['(kick 60 11)']}, 'l2': repeat('(kick 50 180)', 2, 14)}),
        # the free kick at the offside spot (30, 3), taken by r2
        (200, [pmove('r', 2, 30.6, 3, 180)], {'r2': {1: ['(kick 40 0)']}}),
        # corner: r3 kicks over its own goal line beside the goal -> corner_kick_l, l1 takes it
        (215, [bmove(45, -20), pmove('r', 3, 44.5, -20, 0), pmove('l', 1, 30, -25, 0)],
         {'r3': {1: ['(kick 60 0)']}}),
        (230, [pmove('l', 1, 51.5, -33.6, 90)], {'l1': {1: ['(kick 50 60)']}}),
    ]
    return scenario(
        'referee_sequence',
        'Referee decisions, noise off, three players a side (r1 the goalie): l1 kicks over the '
        'touch line (kick_in_r), r2 kicks it in; l1 kicks over the right goal line beside the goal '
        '(goal_kick_r), the goalie kicks it out of the penalty area (play_on); l1 scores (goal_l, '
        '50 stopped cycles, kick_off_r with the players placed), r2 kicks off; l2 beyond the '
        'second-last defender receives l1\'s pass (offside_l, 30 stopped cycles in which the '
        'offenders are moved back, free_kick_r), r2 takes the free kick; r3 kicks over its own '
        'goal line (corner_kick_l), l1 takes the corner.',
        [player('l1'), player('l2'), player('l3'), player('r1', True), player('r2'), player('r3')],
        245, trials, [bmove(0, 30), pmove('l', 1, -0.5, 30, 90)])


def offside():
    trials = [
        # l1 passes to l2 (beyond the line x = 30 of the second-last defender r2); offside spot
        # (30, 3). l5 is a second candidate within 2.5 m of the spot, l4 a teammate behind the
        # line within 2.5 m of it, l3 a candidate far from it who keeps running forward (moved
        # back every cycle of the wait), l2 is given a speed; r3 stands inside the circle.
        (0, [bmove(29.5, 1.2), pmove('l', 1, 29, 1.2, 0), pmove('l', 2, 33, 3, 180),
             pmove('l', 3, 31, 12, 0, 0.5, 0), pmove('l', 4, 29.2, 4.5, 0), pmove('l', 5, 31, 4, 0),
             pmove('r', 1, 50, 0, 180), pmove('r', 2, 30, -5, 180), pmove('r', 3, 31, 1.5, 180)],
         {'l1': {1: ['(kick 30 27)']}, 'l2': repeat('(kick 20 0)', 2, 10),
          'l3': repeat('(dash 100)', 2, 45), 'l5': repeat('(dash 40 90)', 2, 45)}),
        (50, [pmove('r', 2, 31.6, 3, 180)], {'r2': {1: ['(kick 40 0)']}}),
    ]
    return scenario(
        'offside_placement',
        'Offside and the placement during the 30-cycle wait, noise off: l1 passes to l2, who '
        'stands beyond the second-last defender (offside line x = 30, spot (30, 3)); l2 plays it '
        '(offside_l). l5, a second candidate 1.4 m from the spot, l4, a teammate behind the '
        'line 1.7 m from it, l3, a candidate far from it who keeps dashing forward, and r3, an '
        'opponent inside the 2.5 m circle, show where rcssserver moves whom in every cycle of the '
        'wait; then free_kick_r, taken by r2 (moved beside the ball).',
        [player('l1'), player('l2'), player('l3'), player('l4'), player('l5'), player('r1', True),
         player('r2'), player('r3')],
        70, trials, [bmove(29.5, 1.2), pmove('l', 1, 29, 1.2, 0)])


def foul_trial(k0, x, y, tackle, unum=1):
    """As fouls()' trials, with lN the tackler; r1 dashes in the set-up step only (a dash still
    counts for the foul in the next cycle): in the tackle step his dash would race the tackle,
    which rcssserver runs in the order the datagrams happen to be read, and a dash after an
    intentional foul is refused (the fouled player is charged)."""
    setup = ['(change_mode play_on)', bmove(x + 0.75, y), pmove('l', unum, x, y - 0.25, 0, 0, 0.25),
             pmove('r', 1, x + 0.5, y + 0.45, 0)]
    return (k0, setup, {'l%d' % unum: {1: [tackle]}, 'r1': {0: ['(dash 5)']}})


def fouls():
    def trial(k0, x, y, tackle, r1_dashes):
        # At the tackle l1 is at (x, y) facing +x, the ball 0.75 m ahead, r1 between them
        # (kickable, facing the ball's way); r1 dashes (dash 5) in the set-up step and the tackle
        # step if asked. l1 arrives with a speed (0, 0.1): the ball placed at the tackler is then
        # not exactly on him in the step (the server would separate them in a random direction).
        setup = ['(change_mode play_on)', bmove(x + 0.75, y), pmove('l', 1, x, y - 0.25, 0, 0, 0.25),
                 pmove('r', 1, x + 0.5, y + 0.45, 0)]
        cmds = {'l1': {1: [tackle]}}
        if r1_dashes:
            cmds['r1'] = {0: ['(dash 5)'], 1: ['(dash 5)']}
        return (k0, setup, cmds)
    trials = [
        trial(0, 0, 0, '(tackle 0)', True),          # unintentional, seen: foul_charge_l
        trial(45, 10, 10, '(tackle 0 on)', True),    # intentional into a dashing player: yellow
        trial(90, -10, -10, '(tackle 0 on)', False), # intentional, no dash: foul, no card
        trial(135, -45, 10, '(tackle 0)', True),     # in l1's own penalty area: indirect free kick
    ]
    scn = scenario(
        'tackle_fouls',
        'Tackle fouls as rcssserver 19 judges them, noise off, server::foul_detect_probability=1 '
        '(every foul seen; red_card_probability stays 0): l1 tackles a ball 0.75 m ahead with r1 '
        'between them, r1 having the ball kickable and facing its way. Trials every 45 steps: '
        'an unintentional tackle while r1 dashes (foul_charge_l, ball at the tackler, free_kick_r '
        'after 30 cycles); an intentional one (tackle 0 on) while r1 dashes (foul charge on r1, '
        'yellow card); an intentional one on a standing r1 (foul, no card); an unintentional one '
        'in l1\'s own penalty area (indirect_free_kick_r). A second yellow and red cards: the '
        'recordings second_yellow and red_cards.',
        [player('l1'), player('r1')], 180, trials,
        [bmove(0.75, 0), pmove('l', 1, 0, 0, 0), pmove('r', 1, 0.5, 0.45, 0)])
    scn['server_params'] = {'server::foul_detect_probability': 1}
    return scn


# ---- free-kick faults and goal kicks --------------------------------------------------------

def free_kick_faults():
    def retake(k, pid, side, x, y, body, kick='(kick 15 0)'):
        # a player of the other side placed beside the free kick's spot takes it
        return (k, [pmove(side, int(pid[1:]), x, y, body)], {pid: {1: [kick]}})
    twice = {1: ['(kick 10 0)'], 2: ['(dash 30)'], 3: ['(kick 10 0)']}
    trials = [
        # free_kick_l at the centre: l1 kicks, dashes, kicks again (free_kick_fault_l at the
        # ball), free_kick_r after the wait, taken by r2
        (0, [bmove(0, 0), pmove('l', 1, -0.5, 0, 0), '(change_mode free_kick_l)'], {'l1': twice}),
        retake(40, 'r2', 'r', 1.1, 0, 180),
        # the same in l1's own penalty area: the spot goes out of the area to its corner
        (50, [bmove(-45, 5), pmove('l', 1, -45.5, 5, 0), '(change_mode free_kick_l)'], {'l1': twice}),
        retake(90, 'r2', 'r', -36.6, 20.16, 0),
        # kick_in_l with the ball 0.05 m over the touch line: l1 kicks, then dashes into the
        # ball (a collision after a dash is a fault too); the spot is truncated onto the line
        (100, [bmove(10, -34.05), pmove('l', 1, 9.5, -34.05, 0), '(change_mode kick_in_l)'],
         {'l1': {1: ['(kick 10 0)'], 2: ['(dash 100)'], 3: ['(dash 100)'], 4: ['(dash 100)']}}),
        retake(140, 'r2', 'r', 10.9, -34.6, 90),
        # goal_kick_r: the goalie r1 kicks, dashes and kicks again inside his penalty area
        # (free_kick_fault_r, spot out of the area), free_kick_l taken by l2
        (150, [bmove(47, 9.16), pmove('r', 1, 47.6, 9.16, 180), pmove('r', 2, 20, 20, 180),
               '(change_mode goal_kick_r)'], {'r1': twice}),
        retake(190, 'l2', 'l', 36.6, 20.16, 180),
        # goal_kick_r again: an opponent (l2, waiting outside the area) plays the ball while it
        # is still in the area: the goal kick is retaken; then r1 kicks it out (play_on)
        (200, [bmove(47, -9.16), pmove('r', 1, 47.6, -9.16, 180), pmove('l', 2, 35.6, -9.16, 0),
               '(change_mode goal_kick_r)'],
         {'r1': {1: ['(kick 40 0)']}, 'l2': {17: ['(kick 20 0)']}}),
        # r1's long kick hits l2 on its way out (retaken again); with l2 gone it leaves the area
        (222, [pmove('r', 1, 47.6, -9.16, 180)], {'r1': {1: ['(kick 100 0)']}}),
        (232, [pmove('l', 2, 20, -20, 0)], {'r1': {1: ['(kick 100 0)']}}),
    ]
    return scenario(
        'free_kick_faults',
        'Free-kick faults and goal kicks, noise off: free_kick_l at the centre, l1 kicks, dashes '
        'and kicks again (free_kick_fault_l at the ball, free_kick_r 30 cycles later, r2 takes '
        'it); the same in l1\'s own penalty area (the spot moved out of the area to its corner); '
        'kick_in_l with the ball 0.05 m over the touch line, l1 kicks and dashes into it (fault '
        'by a collision, the spot truncated onto the line); goal_kick_r, the goalie r1 kicks, '
        'dashes and kicks again inside the area (free_kick_fault_r, the spot out of the area, '
        'free_kick_l taken by l2); goal_kick_r with l2 playing the ball before it leaves the '
        'area (goal kick retaken), r1\'s long kick hits l2 on its way out (retaken again), with '
        'l2 gone it leaves the area (play_on).',
        [player('l1'), player('l2'), player('r1', True), player('r2')], 245, trials,
        [bmove(0, 0), pmove('l', 1, -0.5, 0, 0), pmove('l', 2, -20, 20), pmove('r', 1, 50, 0, 180),
         pmove('r', 2, 20, 20, 180)])


# ---- back passes and the goalie's catch after them ----------------------------------------

def back_passes():
    # l2 is the goalie; l1, listed first, is the passer (same-cycle commands: l1's first).
    def pass_from(x, y):
        return [pmove('l', 1, x, y, 180), bmove(x - 0.6, y)]
    trials = [
        # the goalie plays the ball himself after l1's pass, then catches: back_pass_l; inside
        # the goal area, so the indirect free kick's spot goes to its front line
        (0, pass_from(-40, 3) + [pmove('l', 2, -50, 3, 0), pmove('r', 1, -20, 25), pmove('r', 2, 0, 20)],
         {'l1': {1: ['(kick 20 0)']}, 'l2': {4: ['(kick 5 0)'], 5: ['(catch 0)']}}),
        (3, [bmove(-49.4, 3)], {}),
        (42, [pmove('r', 2, -46.85, 2.4, 90)], {'r2': {1: ['(kick 15 0)']}}),
        # an opponent's kick after the pass: the catch is allowed (free_kick_l), l2 kicks out
        (50, pass_from(-38, 0) + [pmove('l', 2, -44, 0, 0), pmove('r', 1, -39.2, 0.7, -90),
                                   pmove('r', 2, 0, 20)],
         {'l1': {1: ['(kick 10 0)']}, 'r1': {3: ['(kick 5 0)']}, 'l2': {6: ['(catch 0)'], 10: ['(kick 40 45)']}}),
        (55, [bmove(-43.4, 0)], {}),
        # an opponent's collision in an earlier cycle does not cancel the back pass
        (70, pass_from(-38, 0) + [pmove('l', 2, -44, 0, 0), pmove('r', 1, -40, 0, 0)],
         {'l1': {1: ['(kick 10 0)']}, 'l2': {9: ['(catch 0)']}}),
        (78, [bmove(-43.4, 0)], {}),
        (112, [pmove('r', 2, -43.4, -0.6, 90), pmove('r', 1, -20, 25)], {'r2': {1: ['(kick 15 0)']}}),
        # an opponent's kick, then the goalie's own, then his catch: allowed (free_kick_l)
        (125, [pmove('r', 1, -40, 0, 180), bmove(-40.6, 0), pmove('l', 1, -30, 10), pmove('l', 2, -44, 0, 0),
               pmove('r', 2, 0, 20)],
         {'r1': {1: ['(kick 10 0)']}, 'l2': {4: ['(kick 5 0)'], 5: ['(catch 0)'], 9: ['(kick 40 45)']}}),
        (128, [bmove(-43.4, 0)], {}),
        # the passer is forgotten when the mode changes (the trainer's free_kick_l with the
        # ball rolling, play_on at once): the catch is allowed
        (140, pass_from(-38, 0) + [pmove('l', 2, -44, 0, 0)],
         {'l1': {1: ['(kick 10 0)']}, 'l2': {6: ['(catch 0)'], 10: ['(kick 40 45)']}}),
        (143, ['(change_mode free_kick_l)'], {}),
        (145, [bmove(-43.4, 0)], {}),
    ]
    return scenario(
        'back_passes',
        'Back passes and the goalie\'s catch after them, noise off; l2 is the goalie, l1 the '
        'passer; the trainer puts the passed ball in front of the goalie (a trainer move is no '
        'touch). The goalie plays the ball himself after l1\'s pass, then catches in his goal area '
        '(back_pass_l, the ball to the goal area\'s front line, indirect_free_kick_r taken by r2); '
        'r1 kicks the pass before the catch (no back pass, free_kick_l); r1 only collides with '
        'the pass in an earlier cycle (back_pass_l); r1 kicks, then the goalie plays the ball '
        'himself and catches (allowed); the trainer changes the mode while the pass rolls (passer forgotten, '
        'allowed).',
        [player('l1'), player('l2', True), player('r1'), player('r2')], 160, trials,
        pass_from(-40, 3) + [pmove('l', 2, -50, 3, 0), pmove('r', 1, -20, 25), pmove('r', 2, 0, 20)])


# ---- half time, the second half's kick-off, time over ------------------------------------

def halves():
    trials = [
        # l1 runs (stamina used), then scores: goal_l, kick_off_r after the wait, r2 kicks off
        (0, [], {'l1': repeat('(dash 100)', 0, 9)}),
        (12, [bmove(40, 0), pmove('l', 1, 39.5, 0, 0)], {'l1': {1: ['(kick 100 0)']}}),
        (40, [pmove('l', 1, -25, 3, 0)], {}),
        (75, [pmove('r', 2, 0.5, 0, 180)], {'r2': {1: ['(kick 30 0)']}, 'l1': repeat('(dash 100)', 2, 20)}),
        # half time at time 50 (before_kick_off, ball at the centre, kick-off side right, l1
        # out of the centre circle); the trainer's (start) gives kick_off_r, r2 kicks off
        (108, [pmove('l', 1, -3, 1, 0)], {}),
        (118, ['(start)'], {}),
        (122, [pmove('r', 2, 0.5, 0, 180)], {'r2': {1: ['(kick 30 90)']}, 'l1': repeat('(dash 100)', 2, 30)}),
    ]
    scn = scenario(
        'halves',
        'Half time, the second half\'s kick-off and time over, noise off, server::half_time=5 '
        '(50 cycles a half): l1 runs, then scores (goal_l, kick_off_r, r2 kicks off); at time 50 '
        'half_time (before_kick_off, the ball to the centre, l1 out of the centre circle, time '
        'held); the trainer\'s (start) gives kick_off_r, r2 kicks off, l1 runs on; at time 100, '
        '1-0, time_up and time_over (nothing moves any more).',
        [player('l1'), player('l2'), player('r1', True), player('r2')], 175, trials,
        [bmove(0, 10), pmove('l', 1, -20, 10, 0), pmove('l', 2, -30, -10), pmove('r', 1, 50, 0, 180),
         pmove('r', 2, 10, -10, 180)])
    scn['server_params'] = {'server::half_time': 5}
    return scn


# ---- who touched the ball last: kick-ins, corners, goal kicks ----------------------------

def last_touch():
    def setup(*moves):
        return ['(change_mode play_on)'] + list(moves)
    away = [pmove('l', 2, -30, -20), pmove('r', 2, 30, -20, 180)]
    trials = [
        # l1 kicks toward the touch line; the ball ends its crossing step on r2, who stands
        # outside the pitch: r2 touched it last (kick_in_l, the ball truncated onto the line)
        (0, setup(bmove(0, 30), pmove('l', 1, 0, 29.4, 90), pmove('r', 2, 0, 34.6, 180),
                  pmove('l', 2, -30, -20), pmove('r', 1, 50, 0, 180)),
         {'l1': {1: ['(kick 40 0)']}}),
        # l1 and r2 kick in the same cycle, l1 harder: the stronger kick is the last touch
        # (kick_in_r), whichever arrived last
        (20, setup(bmove(10, 31), pmove('l', 1, 10, 30.4, 90), pmove('r', 2, 10, 31.6, -90)),
         {'l1': {1: ['(kick 100 0)']}, 'r2': {1: ['(kick 10 180)']}}),
        # l1's kick and r2's collision in the same cycle: the collision does not override the
        # kick (kick_in_r)
        (40, setup(bmove(20, 31.7), pmove('l', 1, 20, 31.1, 90), pmove('r', 2, 20, 34.5, 180)),
         {'l1': {1: ['(kick 100 0)']}}),
        # r2 kicks over his own goal line beside the goal; the ball ends that step on l2
        # behind the line: a touch past the goal line does not count (corner_kick_l)
        (60, setup(bmove(48, 25), pmove('r', 2, 47.4, 25, 0), pmove('l', 2, 53.2, 25, 0),
                   pmove('l', 1, 20, 10)),
         {'r2': {1: ['(kick 40 0)']}}),
        # the goalie r1 punches (catch_probability 0) a ball rolling along his area out over
        # his goal line: a punch is a touch (corner_kick_l, lower corner)
        (80, setup(pmove('r', 1, 51, -10, 0), bmove(51.424, -10.424, 0, 1), pmove('l', 2, -30, -20),
                   pmove('r', 2, 30, -20, 180)),
         {'r1': {0: ['(catch -45)']}}),
        # a punch outside the penalty area is a catch fault (free_kick_l after the wait)
        (100, setup(pmove('r', 1, 30, 0, 0), bmove(30.424, -0.424, 0, 1)), {'r1': {0: ['(catch -45)']}}),
    ]
    scn = scenario(
        'last_touch',
        'Who touched the ball last, noise off, server::catch_probability=0 (every catch in reach '
        'is a punch); every trial starts from the trainer\'s play_on: l1 kicks toward the touch '
        'line and the ball ends its crossing step on r2 standing outside (kick_in_l at the '
        'line); l1 and r2 kick in one cycle, l1 harder (kick_in_r); l1\'s kick and r2\'s collision '
        'in one cycle (kick_in_r); r2 kicks over his goal line and the ball ends that step on l2 '
        'behind the line, a touch that does not count (corner_kick_l); the goalie r1 punches a '
        'rolling ball out over his goal line (corner_kick_l); r1 punches outside his area '
        '(catch_fault_r, free_kick_l).',
        [player('l1'), player('l2'), player('r1', True), player('r2')], 140, trials,
        [bmove(0, 30), pmove('l', 1, 0, 29.4, 90)] + away)
    scn['server_params'] = {'server::catch_probability': 0}
    return scn


# ---- the goalie holding the ball ----------------------------------------------------------

def goalie_holding():
    catch = [bmove(-44.4, 0), pmove('l', 1, -45, 0, 0)]
    trials = [
        # l1 (goalie) catches, moves with the ball four times (goalie_max_moves -1: no limit),
        # dashes while holding it, moves again and finally out of his area: the held ball
        # outside the area is a catch fault (free_kick_r after the wait)
        (0, catch + [pmove('l', 2, -20, 20), pmove('r', 1, 20, 0, 180)],
         {'l1': {1: ['(catch 0)'], 3: ['(move -46 5)'], 5: ['(move -47 -5)'], 7: ['(move -44 8)'],
                 9: ['(dash 100)'], 10: ['(dash 100)'], 11: ['(move -40 8)'], 12: ['(dash 100)'],
                 14: ['(move -30 0)']}}),
        # l1 catches, l2 kicks the held ball: the free kick is taken (play_on)
        (50, ['(change_mode play_on)'] + catch + [pmove('l', 2, -44.4, 0.9, -90)],
         {'l1': {1: ['(catch 0)']}, 'l2': {4: ['(kick 30 90)']}}),
        # r1, not a goalie, sends catch then dash in one cycle: the catch takes the body
        # command and fails, the dash is refused
        (70, [bmove(0.6, 10), pmove('r', 1, 0, 10, 0)], {'r1': {1: ['(catch 0)', '(dash 100)']}}),
    ]
    scn = scenario(
        'goalie_holding',
        'The goalie holding the ball, noise off, server::goalie_max_moves=-1 (no limit): l1 (goalie) '
        'catches, moves with the ball four times, dashes while holding it and moves again, then '
        'moves out of his penalty area (catch_fault_l, free_kick_r); l1 catches and his teammate '
        'l2 kicks the held ball (play_on); r1, a field player, sends catch and dash in one cycle '
        '(the catch takes the body command, the dash is refused).',
        [player('l1', True), player('l2'), player('r1')], 85, trials,
        catch + [pmove('l', 2, -20, 20), pmove('r', 1, 20, 0, 180)])
    scn['server_params'] = {'server::goalie_max_moves': -1}
    return scn


# ---- where restarts are placed: the left goal's corners and goal kicks -------------------

def restart_spots():
    def shot(k0, kicker, x, y, body):
        side, unum = kicker[0], int(kicker[1:])
        # the kicker 0.6 m behind the ball, the other player out of the way
        behind = {0: (-0.6, 0), 180: (0.6, 0), 90: (0, -0.6)}[body]
        other = pmove('r', 1, 20, 0, 180) if side == 'l' else pmove('l', 1, -20, 0, 0)
        return (k0, ['(change_mode play_on)', bmove(x, y), pmove(side, unum, x + behind[0], y + behind[1], body),
                     other], {kicker: {1: ['(kick 60 0)']}})
    trials = [
        shot(0, 'l1', -45, 20, 180),    # l1 over his own goal line, upper side: corner_kick_r
        shot(20, 'l1', -45, -20, 180),  # lower side: corner_kick_r at (-51.5, -33)
        shot(40, 'r1', -45, 20, 180),   # r1 over the left goal line: goal_kick_l at (-47, 9.16)
        shot(60, 'r1', -45, -20, 180),  # lower side: goal_kick_l at (-47, -9.16)
        shot(80, 'r1', -5, 25, 90),     # r1 over the upper touch line: kick_in_l
    ]
    return scenario(
        'restart_spots',
        'Where the referee puts the ball for restarts at the left goal and the upper touch line, '
        'noise off, each trial from the trainer\'s play_on: l1 kicks over his own goal line '
        'beside the goal, upper and lower side (corner_kick_r at (-51.5, +-33)); r1 does the '
        'same (goal_kick_l at (-47, +-9.16)); r1 kicks over the upper touch line (kick_in_l).',
        [player('l1'), player('r1')], 100, trials,
        [bmove(0, 0), pmove('l', 1, -20, 0, 0), pmove('r', 1, 20, 0, 180)])


# ---- proper goal kicks: the ball must leave the area --------------------------------------

def proper_goal_kicks():
    trials = [
        # goal_kick_r: r1 plays the ball softly, it stops inside the area (goal kick retaken),
        # twice; the third time the opponents get a free kick (max_goal_kicks 3)
        (0, [bmove(47, 9.16), pmove('r', 1, 47.6, 9.16, 180), '(change_mode goal_kick_r)'],
         {'r1': {1: ['(kick 5 0)'], 51: ['(kick 5 0)'], 101: ['(kick 5 0)']}}),
    ]
    scn = scenario(
        'proper_goal_kicks',
        'Goal kicks with server::proper_goal_kicks=1, noise off: in goal_kick_r the goalie r1 '
        'plays the ball softly and it stops (speed below stopped_ball_vel) inside the penalty '
        'area: the goal kick is retaken, twice; the third time (max_goal_kicks 3) the opponents '
        'get a free kick at the ball, moved out of the area.',
        [player('l1'), player('r1', True)], 175, trials,
        [bmove(47, 9.16), pmove('l', 1, 0, 0, 0), pmove('r', 1, 47.6, 9.16, 180)])
    scn['server_params'] = {'server::proper_goal_kicks': 1}
    return scn


# ---- older client protocols (15, 16, 17) ----------------------------------------------------

def protocol(version):
    """Players that (init ... (version V)) with V < 18: the v14 serializer (no change_focus,
    no focus_point), no automatic synch_see (classic see timing on the 37.5 ms sub-ticks) unless
    the client asks for it, parameters by version."""
    players = [player('l1'), player('l2', True), player('r1'), player('r2')]
    setup = [bmove(-9.3, 0), pmove('l', 1, -10, 0, 0), pmove('l', 2, -45, 0, 0),
             pmove('r', 1, 5, 8, 180), pmove('r', 2, 15, -6, 180)]
    trials = [
        (0, [], {
            # l1 asks for synch_see (its see then comes once a cycle, after sense_body)
            'l1': {0: ['(change_view normal)'], 2: ['(kick 40 10)'], 3: ['(dash 60)'],
                   6: ['(turn 30)'], 8: ['(change_view wide)'], 12: ['(change_view narrow low)'],
                   15: ['(dash 80)', '(turn_neck 40)'], 20: ['(change_view narrow)'],
                   24: ['(change_focus 5 10)'], 30: ['(change_view normal)'], 40: ['(kick 30 -20)']},
            # l2 (goalie) stays on the classic timing: narrow-low (every sub-tick) at first, then
            # normal, wide low, narrow high, wide high
            'l2': {6: ['(change_view normal high)'], 10: ['(dash 50)'], 14: ['(turn 90)'],
                   20: ['(change_view wide low)'], 28: ['(turn_neck -60)'],
                   34: ['(change_view narrow)'], 44: ['(change_view wide)']},
            'r1': {3: ['(change_view normal)'], 5: ['(turn 45)'], 9: ['(dash 100)'],
                   16: ['(change_view narrow high)'], 25: ['(change_view wide)'],
                   33: ['(change_view normal low)'], 38: ['(dash 70 90)']},
            # r2 switches to synch_see in the middle of the game
            'r2': {2: ['(change_view normal)'], 7: ['(dash 40)'], 11: ['(synch_see)'],
                   13: ['(change_view wide low)'], 18: ['(change_view narrow)'], 26: ['(turn -50)'],
                   36: ['(change_view wide)']},
        }),
        # the trainer changes r1's type (its goalie form is disabled in rcssserver 19)
        (4, ['(change_player_type TeamR 1 2)'], {}),
        (30, [bmove(-20, 10, 1.2, -0.4)], {}),
    ]
    scn = scenario(
        'protocol_v%d' % version,
        'Clients of protocol version %d, noise off: l1 asks for (synch_see) in the setup round, '
        'l2 (goalie), r1 and r2 see on the classic timing (narrow low at first, every visual '
        'sub-tick, to fix the see counters), r2 switches to synch_see at step 11; change_view in '
        'every width and quality, dashes, turns, kicks, change_focus; the trainer changes r1 to '
        'type 2 and places the ball.' % version,
        players, 50, trials, setup)
    scn['version'] = version
    scn['setup']['players'] = {
        'l1': ['(change_view narrow low)', '(synch_see)'],
        'l2': ['(change_view narrow low)'],
        'r1': ['(change_view narrow low)'],
        'r2': ['(change_view narrow low)'],
    }
    return scn


# ---- extra time and the penalty shoot-out ------------------------------------------------

PENALTY_PARAMS = {
    'server::half_time': 5, 'server::extra_half_time': 3, 'server::nr_extra_halfs': 2,
    'server::penalty_shoot_outs': 'true', 'server::pen_nr_kicks': 2, 'server::pen_max_extra_kicks': 1,
    'server::pen_dist_x': 11, 'server::pen_setup_wait': 8, 'server::pen_ready_wait': 5,
    'server::pen_taken_wait': 15, 'server::pen_before_setup_wait': 5,
    'server::pen_random_winner': 'false', 'server::pen_allow_mult_kicks': 'true',
    'server::pen_coach_moves_players': 'true', 'server::golden_goal': 'false',
}

# (setup step, ready step, taker, kick, trainer moves at the setup step beside the taker's,
# other players' commands from the ready step on)
# for the drawn penalty_onfield_l with the left team kicking first: every kick at the left
# goal, the ball at (-41.5, 0); the taker 1.5 m behind it, facing the goal, dashes once
# (the ball is then kickable) and kicks.
PENALTY_KICKS = [
    (166, 174, 'l2', '(kick 100 -25)', [], {}),                         # scores
    (188, 197, 'r2', '(kick 60 0)', [pmove('l', 1, -51, 0, 0)],         # caught by l1
     {'l1': {9: ['(catch 0)']}}),
    (212, 221, 'l3', '(kick 100 45)', [], {}),                          # wide: missed
    (237, 246, 'r3', '(kick 100 20)', [], {}),                          # scores: 1-1
    (260, 269, 'l4', '(kick 100 -15)', [], {}),                         # scores
    (283, 292, 'r4', '(kick 15 0)', [], {}),                            # stops short: missed
]


def extra_time_penalties():
    def kick_off(k, kicker, direction):
        side, unum = kicker[0], int(kicker[1:])
        body = 0 if side == 'l' else 180
        return (k, [pmove(side, unum, -0.5 if side == 'l' else 0.5, 0, body)],
                {kicker: {1: ['(kick 20 %d)' % direction]}})
    trials = [
        # half time at time 50 (step 49), the trainer's (start): kick_off_r, r2 kicks off
        (52, ['(start)'], {}), kick_off(53, 'r2', 90),
        # 0-0 at time 100: time_extended (before_kick_off), the first extra half: kick_off_l
        (104, ['(start)'], {}), kick_off(105, 'l2', 90),
        # time 130: the second extra half, kick_off_r
        (136, ['(start)'], {}), kick_off(137, 'r2', -90),
    ]
    previous = None
    for n, (setup, ready, taker, kick, moves, others) in enumerate(PENALTY_KICKS):
        side, unum = taker[0], int(taker[1:])
        # the last taker away from the spot: the referee would put every taker on the same
        # point of the centre circle, and players on one spot are separated at random
        away = [pmove(previous[0], int(previous[1:]), -30, (n + 1) // 2 * 8 * (-1) ** n)] if previous else []
        trials.append((setup, [pmove(side, unum, -40, 0, 180)] + moves + away, {}))
        previous = taker
        trials.append((ready, [], dict(others, **{taker: {0: ['(dash 100)'], 1: [kick]}})))
    scn = scenario(
        'extra_time_penalties',
        'Extra time and the penalty shoot-out, noise off, server::half_time=5, extra_half_time=3 '
        '(50 and 30 cycles), two extra halves, pen_nr_kicks 2, pen_max_extra_kicks 1, pen_dist_x '
        '11, short waits, the referee placing players (pen_coach_moves_players): 0-0 after '
        'normal time and both extra halves (time_extended, kick-offs r, l, r); penalty_onfield_l '
        'and the left team first (drawn by rcssserver); l2 scores, the goalie l1 catches r2\'s '
        'kick, l3 shoots wide, r3 scores, l4 scores, r4\'s kick stops short (penalty_taken times '
        'out): penalty_winner_l, time_over.',
        [player('l1', True), player('l2'), player('l3'), player('l4'),
         player('r1', True), player('r2'), player('r3'), player('r4')], 320, trials,
        [bmove(0, 0), pmove('l', 1, -50, 0, 0), pmove('l', 2, -10, 5, 0), pmove('l', 3, -20, -10, 0),
         pmove('l', 4, -5, 20, 0), pmove('r', 1, 50, 0, 180), pmove('r', 2, 10, -5, 180),
         pmove('r', 3, 20, 10, 180), pmove('r', 4, 5, -20, 180)])
    scn['server_params'] = dict(PENALTY_PARAMS)
    # rcssserver draws the goal and the first taker from its clock-seeded generator
    scn['draws'] = {'log': 'player_l_1.log', 'lines': ['(hear 160 referee penalty_onfield_l)',
                                                       '(hear 160 referee penalty_setup_l)']}
    return scn


# The shoot-out without the referee's help (pen_coach_moves_players off): the trainer places
# everyone for each kick, at its setup step: the taker by the ball, his team's goalie beside
# the pitch, the defending goalie on his goal line, the others at their spots in the centre
# circle. For the drawn penalty_onfield_l with the left team first, as above.
CIRCLE = {'l2': (-3, 3), 'l3': (-3, -3), 'l4': (-5, 0), 'r2': (3, 3), 'r3': (3, -3), 'r4': (5, 0)}


def penalty_placement(taker, taker_pos=(-40, 0), goalie_on_pitch=False):
    side = taker[0]
    other = 'r' if side == 'l' else 'l'
    waiting = (-51.5, 3) if goalie_on_pitch else (-53, 25 if side == 'l' else -25)
    moves = [pmove(side, 1, waiting[0], waiting[1], 0), pmove(other, 1, -51.5, 0 if not goalie_on_pitch else -3, 0)]
    # the taker last: the last one may still stand on his spot, and a player moved onto
    # another is pushed away in a random direction
    moves += [pmove(pid[0], int(pid[1:]), x, y, 0) for pid, (x, y) in CIRCLE.items() if pid != taker]
    return moves + [pmove(side, int(taker[1:]), taker_pos[0], taker_pos[1], 180)]


def penalty_fouls():
    trials = [
        # l2 kicks in penalty_setup_l: penalty_foul_l, penalty_miss_l
        (0, [], {'l2': {2: ['(kick 50 0)']}}),
        # r2 taps the ball, then kicks it again (pen_allow_mult_kicks off): penalty_foul_r
        (9, penalty_placement('r2', (-40.9, 0)), {}),
        (18, [], {'r2': {0: ['(kick 10 0)'], 1: ['(kick 10 0)']}}),
        # while l3 is ready, the trainer puts r3 outside the centre circle: penalty_foul_r,
        # penalty_score_l
        (26, penalty_placement('l3'), {}),
        (35, [pmove('r', 3, -20, 0, 0)], {}),
        # the same for r3's kick with l2 outside the circle: penalty_score_r
        (42, penalty_placement('r3'), {}),
        (51, [pmove('l', 2, -20, 5, 0)], {}),
        # l4's team's goalie stays on the pitch: at the end of setup penalty_foul_l, miss
        (58, penalty_placement('l4', goalie_on_pitch=True), {}),
        # r4 scores: 1-2 with every kick of the left team taken, penalty_winner_r and
        # time_over in the same cycle
        (73, penalty_placement('r4'), {}),
        (81, [], {'r4': {0: ['(dash 100)'], 1: ['(kick 100 -25)']}}),
    ]
    scn = scenario(
        'penalty_fouls',
        'A penalty shoot-out straight away (nr_normal_halfs 0, nr_extra_halfs 0), noise off, '
        'pen_coach_moves_players off, pen_allow_mult_kicks off, pen_nr_kicks 3, pen_dist_x 11; '
        'the trainer places everyone for each kick; penalty_onfield_l and the left team first '
        '(drawn by rcssserver): l2 kicks in penalty_setup_l (penalty_foul_l, miss); r2 kicks '
        'twice (penalty_foul_r); r3 outside the centre circle while l3 is ready (penalty_foul_r, '
        'score_l); l2 outside while r3 is ready (score_r); the left goalie on the pitch at the '
        'end of l4\'s setup (penalty_foul_l); r4 scores: penalty_winner_r and time_over at once.',
        [player('l1', True), player('l2'), player('l3'), player('l4'),
         player('r1', True), player('r2'), player('r3'), player('r4')], 95, trials,
        penalty_placement('l2', (-41, 0)))
    scn['server_params'] = dict(PENALTY_PARAMS, **{
        'server::nr_normal_halfs': 0, 'server::nr_extra_halfs': 0, 'server::pen_nr_kicks': 3,
        'server::pen_coach_moves_players': 'false', 'server::pen_allow_mult_kicks': 'false'})
    scn['draws'] = {'log': 'player_l_1.log', 'lines': ['(hear 1 referee penalty_onfield_l)',
                                                       '(hear 1 referee penalty_setup_l)']}
    return scn


def penalty_saves():
    # the last taker is moved away before the next one is put on his spot (see above)
    trials = [
        # l2 plays the ball back out of the area; the trainer puts the goalie r1 in front of
        # it and he catches outside his area: penalty_foul_r, score_l
        (8, [], {'l2': {0: ['(kick 25 0)']}}),
        (21, [pmove('r', 1, -34.6, 0, 180)], {'r1': {0: ['(catch 0)']}}),
        # before r2 kicks, the trainer puts l3 (a defending field player) by the ball and he
        # kicks it: penalty_foul_l, score_r
        (29, [pmove('r', 2, -40, 0, 180)], {}),
        (36, [pmove('l', 3, -41.5, 0.7, -90)], {'l3': {0: ['(kick 50 0)']}}),
        # l3 kicks; then the trainer puts r3 (a defender) by the rolling ball and he kicks it:
        # a second player touching the ball after the taker is the taking team's foul in
        # rcssserver (penalty_foul_l, miss_l), whichever team he plays for
        (43, [pmove('r', 2, -20, 8), pmove('l', 3, -40, 0, 180)], {}),
        (51, [], {'l3': {0: ['(dash 100)'], 1: ['(kick 30 0)']}}),
        (56, [pmove('r', 3, -44.2, 0.5, -90)], {'r3': {0: ['(kick 50 90)']}}),
        # r3 kicks; the trainer puts his own goalie r1 by the rolling ball and he catches it:
        # penalty_foul_r, miss_r; 1-1 after the extra kicks
        (63, [pmove('l', 3, -20, -8), pmove('r', 3, -40, 0, 180)], {}),
        (71, [], {'r3': {0: ['(dash 100)'], 1: ['(kick 30 0)']}}),
        (76, [pmove('r', 1, -44.9, 0, 0)], {'r1': {0: ['(catch 0)']}}),
        # kick 5 (more than 2 * (pen_nr_kicks + pen_max_extra_kicks)): whatever it gives,
        # penalty_draw (pen_random_winner off), time_over; l4 does not kick (ready times out)
    ]
    scn = scenario(
        'penalty_saves',
        'A penalty shoot-out straight away (nr_normal_halfs 0, nr_extra_halfs 0), noise off, '
        'the referee placing players, pen_nr_kicks 1, pen_max_extra_kicks 1, pen_dist_x 11; '
        'penalty_onfield_l and the left team first (drawn by rcssserver): the goalie r1 catches '
        'l2\'s back-played ball outside his area (penalty_foul_r, score_l); the defender l3 '
        'kicks r2\'s rolling ball (penalty_foul_l, score_r); l4 kicks after his teammate l3 '
        '(penalty_foul_l, miss_l); r3 kicks over the touch line (miss_r); a fifth kick, not '
        'taken: penalty_draw, time_over.',
        [player('l1', True), player('l2'), player('l3'), player('l4'),
         player('r1', True), player('r2'), player('r3'), player('r4')], 105, trials,
        [pmove('l', 1, -53, 25), pmove('r', 1, -51.5, 0, 0), pmove('l', 2, -42, 0, 0),
         pmove('l', 3, -3, -3), pmove('l', 4, -5, 0), pmove('r', 2, 3, 3), pmove('r', 3, 3, -3),
         pmove('r', 4, 5, 0)])
    scn['server_params'] = dict(PENALTY_PARAMS, **{
        'server::nr_normal_halfs': 0, 'server::nr_extra_halfs': 0, 'server::pen_nr_kicks': 1})
    scn['draws'] = {'log': 'player_l_1.log', 'lines': ['(hear 1 referee penalty_onfield_l)',
                                                       '(hear 1 referee penalty_setup_l)']}
    return scn


# ---- illegal defense ------------------------------------------------------------------------

ILLEGAL_DEFENSE_PARAMS = {
    'server::illegal_defense_number': 3, 'server::illegal_defense_duration': 8,
    'server::illegal_defense_dist_x': 16.5, 'server::illegal_defense_width': 40.32,
}


def illegal_defense():
    """rcssserver's IllegalDefenseRef: in play_on, with the other team the last to kick and the
    ball in a team's half, at least illegal_defense_number of its players (the goalie too)
    with x beyond its goal line + dist_x and |y| < width / 2 for illegal_defense_duration
    cycles in a row: illegal_defense_X, the ball at (-+41.5, 0), 30 cycles, free_kick."""
    def left(l2, l3, l4, l1=(-50, 0)):
        return [pmove('l', 1, l1[0], l1[1], 0), pmove('l', 2, l2[0], l2[1], 0),
                pmove('l', 3, l3[0], l3[1], 0), pmove('l', 4, l4[0], l4[1], 0)]
    r_kicks = [bmove(-25.5, 0), pmove('r', 1, -25, 0, 180), pmove('r', 2, 10, 20, 180),
               pmove('r', 3, 20, -20, 180)]
    trials = [
        # the goalie l1, l2 and l3 in the zone, r1 kicks softly: the call 8 cycles on, the ball
        # to (-41.5, 0), l2 (3.9 m from it) cleared to 5.5 m in the last 5 cycles of the wait
        (0, r_kicks + left((-44, 3), (-45, -6), (-30, 10)), {'r1': {1: ['(kick 10 0)']}}),
        # free_kick_r at (-41.5, 0): r2 takes it
        (45, [pmove('r', 2, -40.9, 0, 180)], {'r2': {1: ['(kick 30 0)']}}),
        # one fewer (at once: after r2's kick the cleared defenders are still in the zone): l3
        # just short of the zone's x (-35.9), l4 just outside its width (20.3)
        (48, r_kicks + left((-40, 5), (-35.9, -5), (-45, 20.3)), {'r1': {1: ['(kick 10 0)']}}),
        # the counter reset: three in the zone, l3 out of it for one cycle after 5, back in;
        # the call 8 cycles after his return
        (75, r_kicks + left((-40, 5), (-45, -5), (-30, 10)), {'r1': {1: ['(kick 10 0)']}}),
        (81, [pmove('l', 3, -30, -5, 0)], {}),
        (82, [pmove('l', 3, -45, -5, 0)], {}),
        # the defending team kicked last: no count; l4 and r1 kick in the same cycle: nobody
        # kicked last (no count); r1 alone: the call
        (130, ['(change_mode play_on)', bmove(-30, 0), pmove('l', 4, -30.6, 0, 0), pmove('r', 1, -29.4, 0, 180)]
         + left((-40, 5), (-45, -5), (-30.6, 0))[:3], {'l4': {1: ['(kick 10 60)']}}),
        (145, [bmove(-30, 0), pmove('l', 4, -30.6, 0, 0), pmove('r', 1, -29.4, 0, 180)],
         {'l4': {1: ['(kick 10 90)']}, 'r1': {1: ['(kick 10 90)']}}),
        (160, [bmove(-30, 0), pmove('l', 4, -25, 10, 0), pmove('r', 1, -29.4, 0, 180)],
         {'r1': {1: ['(kick 10 0)']}}),
        # the right team's zone: r1, r2, r3 beyond x = 36 after l2's kick: illegal_defense_r,
        # the ball at (41.5, 0), free_kick_l
        (210, ['(change_mode play_on)', bmove(25.5, 0), pmove('l', 2, 25, 0, 0), pmove('l', 3, -10, 0, 0),
               pmove('r', 1, 50, 0, 180), pmove('r', 2, 40, 8, 180), pmove('r', 3, 44, -10, 180)],
         {'l2': {1: ['(kick 10 0)']}}),
    ]
    scn = scenario(
        'illegal_defense',
        'Illegal defense, noise off, server::illegal_defense_number=3, illegal_defense_duration=8 '
        '(dist_x 16.5, width 40.32): the goalie l1, l2, l3 in the left zone after r1\'s kick '
        '(illegal_defense_l after 8 cycles, the ball at (-41.5, 0), l2 cleared to 5.5 m, '
        'free_kick_r, r2 takes it); only two in the zone (one 0.1 m short of its x, one 0.14 m '
        'outside its width): no call; three in, one out for a cycle: the counter starts again; the '
        'defending team kicking last, and kicks of both teams in one cycle: no count; the right '
        'team\'s zone after l2\'s kick (illegal_defense_r, free_kick_l).',
        [player('l1', True), player('l2'), player('l3'), player('l4'), player('r1'), player('r2'),
         player('r3')], 255, trials, r_kicks_setup())
    scn['server_params'] = dict(ILLEGAL_DEFENSE_PARAMS)
    return scn


def r_kicks_setup():
    return [bmove(-25.5, 0), pmove('l', 1, -50, 0, 0), pmove('l', 2, -44, 3, 0), pmove('l', 3, -45, -6, 0),
            pmove('l', 4, -30, 10, 0), pmove('r', 1, -25, 0, 180), pmove('r', 2, 10, 20, 180),
            pmove('r', 3, 20, -20, 180)]


# ---- wind -------------------------------------------------------------------------------------

WIND = {'server::wind_none': 'false', 'server::wind_force': 40, 'server::wind_dir': 60,
        'server::wind_random': 'false'}


def wind_trial(k0, body_r2=90):
    """The ball rolling at 2.0 along +x, l1 dashing 100 along +x, r2 dashing 100 along +y, r1
    backing off (dash -100 facing -x)."""
    return (k0, [bmove(-20, 0, 2.0, 0), pmove('l', 1, -20, 10, 0), pmove('r', 1, 20, 10, 180),
                 pmove('r', 2, 20, -10, body_r2)],
            {'l1': repeat('(dash 100)', 0, 14), 'r2': repeat('(dash 100)', 0, 9),
             'r1': repeat('(dash -100)', 0, 9)})


def wind():
    """rcssserver 19 blows only with wind_rand >= 1e-10 (MPObject::wind); wind_rand = 1e-9
    makes its random part (speed * 1e-9 / (weight * 10000) a cycle) far below print precision,
    so the recording is deterministic. The wind is inverted at half time (Weather::halfTime)."""
    trials = [
        wind_trial(0),
        # the other way, slower: the ball from (10, 20) rolling at (-1.5, -1.0)
        (25, [bmove(10, 20, -1.5, -1.0)], {}),
        # everyone in his own half for half time (at time 50)
        (40, [pmove('l', 1, -10, 10, 0), pmove('r', 1, 20, 10, 180), pmove('r', 2, 20, -5, 90)], {}),
        (55, ['(start)'], {}),
        # the second half: the same trial under the inverted wind
        (57, ['(change_mode play_on)'], {}),
        wind_trial(58),
        (83, [bmove(10, 20, -1.5, -1.0)], {}),
    ]
    scn = scenario(
        'wind',
        'Wind, noise off otherwise, server::wind_none=false, wind_force=40, wind_dir=60, '
        'wind_rand=1e-9 (wind only blows with wind_rand >= 1e-10; this one is deterministic to '
        'print precision), half_time=5: the ball rolling at 2.0 along +x while l1 dashes along +x, '
        'r2 along +y and r1 backs off; the ball rolling at (-1.5, -1.0); half time at time 50 (the '
        'wind turns round), the trainer\'s (start), play_on, the same two trials again.',
        [player('l1'), player('l2'), player('r1'), player('r2')], 100, trials,
        [bmove(-20, 0), pmove('l', 1, -20, 10, 0), pmove('l', 2, -30, -10, 0), pmove('r', 1, 20, 10, 180),
         pmove('r', 2, 20, -10, 90)])
    scn['server_params'] = dict(WIND, **{'server::wind_rand': 1e-9, 'server::half_time': 5})
    return scn


def wind_calm():
    """wind_rand = 0 with a wind_force: rcssserver adds no wind at all."""
    scn = scenario(
        'wind_calm',
        'Wind parameters without wind_rand, noise off: server::wind_none=false, wind_force=40, '
        'wind_dir=60, wind_rand=0: rcssserver adds no wind (MPObject::wind needs wind_rand >= '
        '1e-10): the ball rolling at 2.0 along +x, l1 dashing along +x, r2 along +y, r1 backing off.',
        [player('l1'), player('l2'), player('r1'), player('r2')], 30, [wind_trial(0)],
        [bmove(-20, 0), pmove('l', 1, -20, 10, 0), pmove('l', 2, -30, -10, 0), pmove('r', 1, 20, 10, 180),
         pmove('r', 2, 20, -10, 90)])
    scn['server_params'] = dict(WIND, **{'server::wind_rand': 0})
    return scn


# ---- keepaway --------------------------------------------------------------------------------

def keepaway():
    """rcssserver's KeepawayRef (server::keepaway): the first play_on resets the field; in
    play_on an episode ends when the ball leaves the keepaway area or after the takers had the
    ball (within kickable_area) for 4 analyses with no keeper having it alone; at the end the
    referee says `training Keepaway 1`, puts the keepers near the corners and the takers near
    (-length/2, width/2) at random, the ball at (-length/2 + 4, -width/2 + 4), and recovers
    everyone. The random spots come from rcssserver's clock-seeded generator: the replay
    gives them to fuzzball-server (read off the recorded truth), and every trial starts with
    the trainer placing all five players."""
    def place(l1, l2=(2, -2), r1=(-2, 2)):
        return [pmove('l', 1, l1[0], l1[1], -90), pmove('l', 2, l2[0], l2[1], -90),
                pmove('l', 3, 5, 5, 0), pmove('r', 1, r1[0], r1[1], 90), pmove('r', 2, 0, 5, 0)]
    near_r1 = (-6, -6.7)
    near_l = (-6, -5.3)
    away = (-2, 2)
    trials = [
        # l1 kicks the ball out of the area along +x ('o'); l3 runs meanwhile (stamina used,
        # recovered at the reset)
        (0, [], {'l1': {1: ['(kick 60 0)']}, 'l3': repeat('(dash 100)', 0, 3)}),
        # r1 and l1 both have the ball: the takers' time runs, the reset 4 analyses on ('t')
        (10, place(near_l, r1=near_r1), {}),
        # r1 has it for 2, nobody for 2 (the time stays), r1 again for 2: the reset
        (20, place((-2, -2), r1=near_r1), {}),
        (22, [pmove('r', 1, away[0], away[1], 90)], {}),
        (24, [pmove('r', 1, near_r1[0], near_r1[1], 90)], {}),
        # r1 for 3, then the keeper l2 alone (the time back to 0), then r1 for 4: the reset
        (32, place((-2, -2), r1=near_r1), {}),
        (35, [pmove('r', 1, away[0], away[1], 90), pmove('l', 2, near_l[0], near_l[1], -90)], {}),
        (36, [pmove('r', 1, near_r1[0], near_r1[1], 90), pmove('l', 2, 2, -2, -90)], {}),
        # the trainer puts the ball out of the area
        (46, place((-2, -2)) + [bmove(15, 0)], {}),
    ]
    scn = scenario(
        'keepaway',
        'Keepaway (server::keepaway, 20 x 20, offside off), noise off, keepers l1-l3, takers r1, '
        'r2: the first play_on resets the field; l1 kicks the ball out of the area (episode end, '
        'training Keepaway 1, reset, everyone recovered); r1 and l1 both have the ball (the '
        'takers\' time, reset after 4); r1 for 2, nobody for 2, r1 for 2 (reset); r1 for 3, the '
        'keeper l2 alone, r1 for 4 (reset); the trainer puts the ball out of the area (reset). '
        'The reset spots are drawn by rcssserver at random; every trial places all five players.',
        [player('l1'), player('l2'), player('l3'), player('r1'), player('r2')], 55, trials,
        [bmove(7, -6), pmove('l', 1, 6.3, -6, 0), pmove('l', 2, 8, -8, 0), pmove('l', 3, 5, 5, 0),
         pmove('r', 1, -8, 8, 0), pmove('r', 2, 0, 5, 0)])
    scn['server_params'] = {'server::keepaway': 'true', 'server::keepaway_length': 20,
                            'server::keepaway_width': 20, 'server::keepaway_logging': 'false',
                            'server::use_offside': 'false'}
    # rcssserver's reset spots are random: the determinism check leaves out the players'
    # positions and velocities (everything else must agree)
    scn['random_player_placement'] = True
    return scn

# ---- the trainer's say ---------------------------------------------------------------------

def trainer_say():
    """rcssserver's offline coach (the trainer) `(say MSG)`: every player hears
    `(hear T referee MSG)` at once; MSG is what the scan format takes ([-0-9a-zA-Z ().+*/?<>_]),
    cut to freeform_msg_size, the last closing parenthesis dropped. The online coach (heard as
    online_coach_left / _right): online_coach_say. A
    refused say ((say "quoted"), (say): illegal_command_form) stops rcsstrace, so it is left
    out."""
    long_msg = 'a' * 140
    edge_msg = 'b' * 127
    trials = [
        (2, ['(say hello)'], {}),
        (4, ['(say hello world 1+2=3? <a/b> x_y.z*)'], {}),
        (6, ['(say (nested) parens)'], {}),
        (8, ['(say %s)' % long_msg], {}),
        (10, ['(say %s)' % edge_msg], {}),
        # the trainer and a player in one cycle, then the other player (two players' says in
        # one cycle reach the trainer in the order their datagrams arrive)
        (14, ['(say coach)'], {'l1': {0: ['(say "from l1")']}, 'r1': {1: ['(say "from r1")']}}),
        # in another play mode
        (16, ['(change_mode free_kick_l)', '(say in free kick)'], {}),
        (18, ['(change_mode play_on)'], {}),
    ]
    scn = scenario(
        'trainer_say',
        'The trainer\'s say, noise off, trainer ear on: plain words; the characters the server '
        'takes; nested parentheses; 140 characters (cut to freeform_msg_size 128); 127 characters '
        'and the closing parenthesis; the trainer and '
        'l1 saying in one cycle, r1 in the next; a say in free_kick_l.',
        [player('l1'), player('r1')], 22, trials,
        [bmove(0, 0), pmove('l', 1, -10, 0, 0), pmove('r', 1, 10, 0, 180)])
    scn['trainer'] = {'ear': True}
    return scn

# ---- the online coach's say ----------------------------------------------------------------

def ff(text):
    return '(say (freeform "%s"))' % text


def online_coach_say():
    """The online coaches' (say ...) as rcssserver 19 takes it from a v19 coach: CLANG only
    (freeform `(say (freeform "TEXT"))`; the classic `(say "TEXT")` does not parse), at most
    say_coach_cnt_max freeform says, TEXT at most say_coach_msg_size characters; outside play_on
    at any time, in play_on only in the windows freeform_wait_period / freeform_send_period give
    (counted from the last play_on); queued and heard clang_mess_delay cycles later in play_on,
    at the next step otherwise (the whole queue once the play mode is not play_on), and only by
    the coach's own team. Times: step k is at time k + 1."""
    l, r = 'coach_l', 'coach_r'
    trials = [
        # t2, play_on since 0: refused; the classic forms do not parse
        (1, [], {l: {0: [ff('too early'), '(say "classic form")', '(say hello)']}}),
        # t4 free_kick_l: allowed; 129 characters do not parse, 128 do; a player's say
        (3, ['(change_mode free_kick_l)'],
         {l: {0: [ff('in free kick'), ff('a' * 129), ff('b' * 128)]}, r: {0: [ff('right coach')]},
          'l1': {0: ['(say from_l1)']}}),
        # t5: play_on again (the windows count from here: times 26..29, 46..49, ...)
        (4, ['(change_mode play_on)'], {}),
        (24, [], {l: {0: [ff('period 20')]}}),               # t25: not yet
        (25, [], {l: {0: [ff('window one')]}}),              # t26: heard at t31
        (27, [], {l: {0: [ff('queued two')]}, r: {0: [ff('right in window')]}}),  # t28
        (28, [], {l: {0: [ff('one too many')]}}),            # t29: the fifth
        (29, [], {r: {0: [ff('window closed')]}}),           # t30: period 25
        (31, ['(change_mode free_kick_r)'], {}),             # t32: the queue goes out
        (32, ['(change_mode play_on)'], {}),                 # t33: windows 54..57
        (53, [], {r: {0: [ff('late window')]}}),             # t54: heard at t59
    ]
    scn = scenario(
        'online_coach_say',
        'The online coaches\' say, noise off, both coaches (v19, eye on), trainer ear on, '
        'server::freeform_wait_period=20, freeform_send_period=5, say_coach_cnt_max=4, '
        'clang_mess_delay=5: a freeform say in play_on outside the window (refused), the classic '
        'forms (say "text") and (say text) (do not parse); in free_kick_l: freeform says of both '
        'coaches, 129 characters (refused) and 128 (taken), a player\'s say; play_on again: a say '
        'at period 20 (refused), in the window (heard 5 cycles later), two more (the fifth '
        'refused), one after the window; free_kick_r delivers the queue at once; a late window. '
        'l2 announces CLANG versions 7 to 8, l1 none.',
        [player('l1'), player('l2'), player('r1')], 62, [],
        [bmove(0, 0), pmove('l', 1, -10, 0, 0), pmove('l', 2, -10, 10, 0), pmove('r', 1, 10, 0, 180)])
    for k0, trainer, cmds in trials:
        if trainer:
            scn['commands'].setdefault('trainer', {}).setdefault(str(k0), []).extend(trainer)
        for cid, table in cmds.items():
            for dk, cs in table.items():
                scn['commands'].setdefault(cid, {}).setdefault(str(k0 + dk), []).extend(cs)
    scn['online_coaches'] = [{'id': l, 'side': 'l'}, {'id': r, 'side': 'r'}]
    scn['setup']['players'] = {'l2': ['(clang (ver 7 8))']}
    scn['trainer'] = {'ear': True}
    scn['server_params'] = {'server::freeform_wait_period': 20, 'server::freeform_send_period': 5,
                            'server::say_coach_cnt_max': 4, 'server::clang_mess_delay': 5}
    return scn


# ---- red cards -------------------------------------------------------------------------------

def sent_off_description(what):
    return (what + ' A sent-off player hears the calls, is disabled (parked at (-3 N, -37), '
            'left out of fullstate, his socket closed) and gets nothing more; synch mode no longer '
            'waits for him and his commands go nowhere.')


def second_yellow():
    dashes = {3: ['(dash 100)'], 4: ['(dash 100)'], 5: ['(turn 90)'], 10: ['(dash 100)']}
    t2 = foul_trial(45, 10, -10, '(tackle 0 on)')
    t2[2]['l1'].update(dashes)
    trials = [foul_trial(0, 10, 10, '(tackle 0 on)'), t2]
    scn = scenario(
        'second_yellow',
        sent_off_description(
            'A second yellow card, noise off, server::foul_detect_probability=1, '
            'red_card_probability=0: l1 fouls r1 intentionally (tackle 0 on) after r1 dashed '
            '(yellow_card_l_1, free_kick_r), then again (yellow_card_l_1 and red_card_l_1); l1 '
            'keeps sending dashes and a turn. l2 (parked) gives the truth.'),
        [player('l1'), player('l2'), player('r1')], 95, trials,
        [bmove(10.75, 10), pmove('l', 1, 10, 10, 0), pmove('l', 2, -30, 30, 0), pmove('r', 1, 10.5, 10.45, 0)])
    scn['truth_player'] = 'l2'
    scn['sent_off'] = True
    scn['server_params'] = {'server::foul_detect_probability': 1}
    return scn


def red_cards():
    trials = [foul_trial(0, 10, 10, '(tackle 0 on)'),
              foul_trial(45, 0, 0, '(tackle 0)', unum=2),
              foul_trial(90, -10, -10, '(tackle 0)', unum=2)]
    trials[0][2]['l1'].update({3: ['(dash 100)']})
    scn = scenario(
        'red_cards',
        sent_off_description(
            'Red cards, noise off, server::foul_detect_probability=1, red_card_probability=1: '
            'l1 fouls r1 intentionally after r1 dashed (red_card_l_1 at once, no yellow); l2 '
            'tackles into r1, who dashed, unintentionally (foul_charge_l, yellow_card_l_2), then '
            'again (yellow_card_l_2, red_card_l_2). l3 (parked) gives the truth.'),
        [player('l1'), player('l2'), player('l3'), player('r1')], 140, trials,
        [bmove(10.75, 10), pmove('l', 1, 10, 10, 0), pmove('l', 2, -20, -30, 0), pmove('l', 3, -30, 30, 0),
         pmove('r', 1, 10.5, 10.45, 0)])
    scn['truth_player'] = 'l3'
    scn['sent_off'] = True
    scn['server_params'] = {'server::foul_detect_probability': 1, 'server::red_card_probability': 1}
    return scn


# ---- the drop-ball timers turned off -------------------------------------------------------

def drop_ball_timers(name, params, what):
    trials = [
        # play_on with the ball at rest between the two players for 40 steps, then the
        # left team's free kick that nobody takes, 40 steps more
        (40, [bmove(10, 10), '(change_mode free_kick_l)'], {}),
    ]
    scn = scenario(
        name,
        'The drop-ball timers with %s, noise off: the ball at rest in play_on for 40 steps, '
        'then a free kick that nobody takes for 40 steps.' % what,
        [player('l1'), player('r1')], 80, trials,
        [bmove(0, 0), pmove('l', 1, -10, 0, 0), pmove('r', 1, 10, 5, 180)])
    scn['server_params'] = params
    return scn


def drop_ball_off():
    return drop_ball_timers('drop_ball_off', {'server::drop_ball_time': 0},
                            'server::drop_ball_time=0 (both timers off)')


def ball_stuck_off():
    return drop_ball_timers('ball_stuck_off',
                            {'server::ball_stuck_area': 0, 'server::drop_ball_time': 20},
                            'server::ball_stuck_area=0 (no stuck ball) and drop_ball_time=20 '
                            '(the set play is dropped)')


def main():
    for scn in (collisions(), posts(), referee(), offside(), fouls(), free_kick_faults(),
                back_passes(), halves(),
                last_touch(), goalie_holding(), restart_spots(),
                proper_goal_kicks(), protocol(15), protocol(16), protocol(17),
                extra_time_penalties(), penalty_fouls(), penalty_saves(), illegal_defense(),
                wind(), wind_calm(), keepaway(), trainer_say(), online_coach_say(),
                second_yellow(), red_cards(), drop_ball_off(), ball_stuck_off()):
        d = os.path.join(HERE, scn['name'])
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, 'scenario.json'), 'w') as f:
            json.dump(scn, f, indent=1)
            f.write('\n')
        print('wrote', os.path.join(d, 'scenario.json'))


if __name__ == '__main__':
    main()
