# Fuzzball team configuration, read by fuzzball-player and fuzzball-goalie (--config FILE;
# by default this file, found next to the build). Validated on load: an unknown key, a value
# of the wrong kind or out of range stops the player with an error naming this file and key.

# Decision with the ball: "baseline" = the if-else decision (agent/baseline_decision.hpp:
# shoot at the goal point the opponents reach last, else the safe pass that gains most
# ground, clear when pressed in our third, else dribble where we keep the ball). The
# learned FSA+PHC decision adds its own name.
decision: baseline

# The formation file (zones, kick-off spots, positioning FLC), relative to this file.
formation: formation.yaml

# Log level of the players' spdlog loggers (trace, debug, info, warn, error, off);
# --debug sets debug.
log_level: warn

client:
  # Leave the game (saving the learned vectors first) when the server has said nothing for
  # this many seconds, as librcsc's server_wait_seconds (default 5). 1..3600.
  server_wait_seconds: 5
  # Real-time mode: after a sense_body, wait at most this long (ms) for the cycle's see
  # before deciding without it. The server steps every 100 ms.
  see_wait_ms: 30
  # Say where each of our kicks sends the ball (its position and velocity a cycle later):
  # teammates hear it the next cycle, before their own see could tell them. true | false.
  # (true: 0.3 goals a game more against helios-base, p = 0.78: docs/strength.md.)
  announce_kicks: false
  # A chaser's claim ("the ball is mine in N cycles", said every cycle) also carries the ball
  # as he expects it when the claim is heard, with its uncertainty, when he saw the ball this
  # cycle or kicks it: a teammate looking elsewhere still knows the ball. (A kick said with
  # announce_kicks replaces the claim.) true | false.
  # (true: 2.0 goals a game more against helios-base, p = 0.003 over three seed-paired
  # series: docs/strength.md.)
  ball_in_claims: true
  # In a claim without the ball (between the speaker's sees), the one or two opponents nearest
  # the ball he saw in the last cycle within 20 m of him, where they will be when it is heard.
  # A listener who has not seen such a player since takes the word. true | false.
  opponents_in_claims: false
  # Keep the focus point (v18+, change_focus) on the ball: a see's distance noise on an object
  # halves as it nears the focus point, so the ball and the players around it are measured
  # better. true | false.
  focus_on_ball: false
  # Field players take the wide view (180 degrees, a see every third cycle instead of the
  # normal view's 120 degrees every second) while the ball is further than this (m): more
  # of the players around them, the ball a cycle staler. 0: always the normal view. 0..200.
  wide_view_beyond_m: 0
  # The neck keeps the ball in view while it is nearer than this (m), else it sweeps the field
  # and looks at the ball when its estimate is more than 2 cycles old (a teammate's word
  # refreshes it too): for players not going for the ball, and for the one who is. 0..200.
  look_at_ball_within_m: 15
  chaser_look_at_ball_within_m: 15

roles:
  # Who goes for the ball (thesis 3.5.1): score = intercept cycles - weight * position value,
  # where the fuzzy position value (0..1) rates distance and orientation to ball and goal.
  position_value_weight_cycles: 3.0
  # Scores closer than this count as a tie, which the lower uniform number wins.
  tie_margin_cycles: 1.0
  # The player already chasing keeps the ball unless a teammate is better by this much.
  keep_bonus_cycles: 1.5
  # Teammates not seen for this many cycles do not compete for the ball.
  max_teammate_age_cycles: 15
  # With an opponent controlling the ball (he reaches it within a cycle) nearer our goal
  # than this (m), a second player presses him too (0: one chaser only): of all but the
  # chaser and the goalie, the one who first meets the holder's run from the ball straight
  # at our goal centre, assumed at second_presser_run_speed (m/cycle; helios-base dribbles
  # at about 0.7-1.0; 0: no second presser). He goes to that meeting point, within
  # second_presser_reach_m (m), and stands in the holder's way.
  second_presser_goal_dist_m: 30.0
  second_presser_run_speed: 0.8
  second_presser_reach_m: 0.5
  # The ball kickable for us and for an opponent at once, behind this x (team frame): clear
  # it at once (both kicks count, and a dribble there is lost); -52.5: never.
  contested_clear_x: 0.0
  # A passer says whom his pass is for ("p<unum>", heard the next cycle): for this many
  # cycles, or until someone else plays the ball, the receiver goes for it whatever his
  # own chase judgement says, and the passer leaves it to him. 0: passes are not said.
  pass_call_cycles: 0

set_plays:
  # Cycles the taker waits at the ball before playing it, so teammates reach their spots.
  taker_wait_cycles: 8
  # After this many cycles of one of our set plays, every player near the ball goes for it,
  # well before the referee's drop_ball_time (100): a set play never stalls.
  taker_timeout_cycles: 40
  # Distance kept from the ball during the opponents' set plays (rule: 9.15 m).
  clearance_m: 9.65

tackle:
  # Without the ball, a player tackles a ball an opponent reaches first (or already holds)
  # when the tackle succeeds at least this often: 1 - (x/tackle_dist)^6 - (y/tackle_width)^6
  # for the ball at (x, y) in the body frame. A tackle pushes the ball at up to 2.7 m/cycle
  # (toward their goal, never toward ours) and freezes the tackler for 10 cycles, hit or
  # miss. Through an opponent in the line to the ball only where through_opponent says.
  # Above 1: never tackle.
  min_probability: 0.6
  # A tackle through an opponent standing in the line to the ball: the referee may call it
  # an unintentional foul (foul_detect_probability, 0.5 by default: a free kick for them,
  # indirect in our penalty area; no card). never | outside_our_area | always. (always:
  # 1.7 goals a game more against helios-base, p = 0.22: docs/strength.md.)
  through_opponent: never

opponents:
  # The player type assumed for an opponent whose type we are not told (the server tells
  # each player only his teammates' types): default (type 0) or fastest (of the server's
  # types, the one with the highest top speed, min(player_speed_max, max_dash_power *
  # dash_power_rate * effort_max / (1 - player_decay)): the worst case for our passes and
  # chases). (fastest: 2.2 goals a game more against helios-base, p = 0.15:
  # docs/strength.md.)
  unknown_type: default
  # An opponent not seen for n cycles may have come nearer the ball since: in every intercept
  # table (passes, dribbles, chases) his reach grows by this much (m) a cycle of age, for at
  # most 10 cycles. 0..1.
  reach_per_age_m: 0.0

fullstate:
  # With the server's fullstate on (server::fullstate_l / fullstate_r), what the world model
  # takes from it: our own pose, the ball, the other players, their player types (true or
  # false each; players brings the types too). A part not taken keeps its estimate from
  # what the player sees (and no see tells a type), so a game with one part off measures
  # what seeing that part costs (docs/strength.md). Without fullstate: no effect.
  self: true
  ball: true
  players: true
  types: true

baseline:
  # Shoot from closer than this (m) to the centre of their goal, at the goal point the
  # opponents (their goalie above all) reach last, if the ball crosses the line at least
  # shot_safety_cycles before any of them can reach it.
  shoot_distance_m: 22.0
  shot_safety_cycles: 1
  # Pass receivers between these distances (m), seen within max_teammate_age cycles, and
  # (unless pressed) no more than pass_back_m behind us. A pass is safe when the receiver
  # reaches the ball pass_safety_cycles before any opponent (intercept table of the kick).
  pass_min_m: 5.0
  pass_max_m: 30.0
  pass_back_m: 5.0
  max_teammate_age: 10
  pass_safety_cycles: 2
  # Through passes (through_passes: true | false) aim through_lead_m (m) ahead of the
  # receiver (toward their goal) and arrive at through_end_speed (m/cycle); they must be
  # safe by through_extra_safety_cycles more than pass_safety_cycles. Plain passes arrive
  # at pass_end_speed. (Against helios-base through passes were kept 57 % of the time,
  # plain ones 87 %; without them 1.8 goals a game fewer against, p = 0.011 over three
  # 12-game pairs: docs/strength.md.)
  through_passes: false
  through_extra_safety_cycles: 0
  through_lead_m: 6.0
  pass_end_speed: 0.9
  through_end_speed: 1.4
  # A pass one kick cannot send at that speed needs two or three kicks and leaves later: it
  # must then be safe by multi_kick_delay_cycles more, unless the pass one kick can send now
  # (slower, arriving at pass_min_end_speed m/cycle or faster) is safe; that one is preferred.
  pass_min_end_speed: 0.4
  multi_kick_delay_cycles: 2
  # Unpressed, a pass must move the ball at least this far (m) forward of us.
  pass_gain_m: 3.0
  # An opponent within this distance (m) of the ball presses the player.
  pressed_m: 4.0
  # Pressed behind this x with no safe pass, clear the ball (-17.5: our third).
  own_area_clear_x: -17.5
  # Dribble kicks go dribble_kick_m (m) ahead, in the direction (within 90 degrees of the
  # goal's) where we reach the ball at least dribble_safety_cycles before any opponent.
  dribble_kick_m: 3.0
  dribble_safety_cycles: 2

stamina:
  # Stamina each kind of run keeps in reserve (the dash power falls so it never goes below).
  # The recovery drops below recover_dec_thr * stamina_max = 2400 (until the next half):
  # stay above it.
  # Going for the ball (chase, intercept, the dribbler's runs):
  chase_reserve: 2600
  # Positioning in open play and around set plays:
  position_reserve: 4000
  # The goalie's guard moves (a save spends whatever it needs):
  goalie_guard_reserve: 2600
  # Every stamina point spent is recovered from the stamina capacity (130600, restored at
  # the second half's kick-off): positioning with the ball farther than urgent_ball_dist_m
  # (m) from the player and from our goal dashes at capacity_share times the power the
  # capacity affords over the rest of the game, but at least min_position_power. (Over the
  # rest of the half instead, at share 1.5, 2 or 3, measured worse: docs/strength.md.)
  urgent_ball_dist_m: 20.0
  capacity_share: 3.0
  min_position_power: 60.0

goalie:
  # Guarding, the goalie stands on the bisector of the angle the posts make at the ball,
  # line_depth_m (m) in front of the goal line plus guard_advance_share of the ball's distance
  # from there (up to 40 m), at most guard_max_depth_m out: near the line for a ball close
  # in. (Measured against helios-base: standing further out for a near ball, 0.15 x (40 m -
  # distance) up to 7 m, saved 35% of the shots on target where this saved 54%.) ...
  line_depth_m: 1.5
  guard_advance_share: 0.05
  guard_max_depth_m: 4.5
  # A guard move shorter than face_ball_within_m (m) toward a spot more than
  # face_ball_tolerance_deg away from the ball's direction keeps the ball in front (back and
  # side dashes, turning to the ball first when it is that far off the body); a goalie who
  # turns to run there cannot see the shot that comes meanwhile.
  face_ball_within_m: 8.0
  face_ball_tolerance_deg: 70.0
  # ... advancing toward the ball at most this far (m) from the goal centre.
  max_advance_m: 12.0
  # Leave the goal for a loose ball the goalie reaches this many cycles before any opponent.
  leave_goal_margin_cycles: 2.0
  # After a catch, wait this many cycles (teammates spread out) before the kick out.
  kick_out_wait_cycles: 20
  # With the ball this near (m) our goal centre the goalie keeps the narrow view (a see
  # every cycle in synch mode) and its neck on the ball.
  watch_ball_within_m: 35.0
  # No catch within this many cycles of the goalie's own kick while nobody else touched the
  # ball (a weak kick out would be caught again and again); it clears the ball instead.
  no_recatch_cycles: 10
  # An opponent with the ball at his feet this near (m) our goal centre, inside our penalty
  # area, with nobody of ours there before the goalie: the goalie runs at the ball (a shorter
  # shot angle, and a catch when a dribble kick brings the ball within reach). 0: never. 0..20.
  rush_within_m: 0

coach:
  # fuzzball-coach (the online coach) gives every player a heterogeneous type before the
  # first kick-off. Each role rates the types the server offers: every metric below is
  # rescaled to 0..1 over those types (the worst 0, the best 1) and weighted, and the roles
  # choose in pick_order, each player the best-rated type still free (at most pt_max players
  # of a type; after the first kick-off at most subs_max changes, never in play_on).
  # The goalie keeps the default type 0 (and no field player gets it): true / false (then
  # he keeps the type the server gives him).
  goalie_keeps_default: true
  # A defender or midfielder whose formation zone centre (config/formation.yaml) is at
  # least this far (m) from the long axis plays "wide" (the flanks run most). 0..34.
  wide_min_abs_y_m: 15.0
  # With fewer than eleven players on the field, assign those who are there once no one
  # new has come for this many cycles (later ones get their types when they appear). 0..6000.
  team_wait_cycles: 30
  # The order in which the roles choose (each of forward, wide, midfielder, defender once).
  pick_order: [forward, wide, midfielder, defender]
  # Weights (0..100, at least one above 0 per role) of the metrics:
  #   speed:   real top speed, min(player_speed_max,
  #            max_dash_power * dash_power_rate * effort_max / (1 - player_decay))
  #   stamina: the speed the type holds for ever, dashing with the stamina it recovers each
  #            cycle: the same with stamina_inc_max in place of max_dash_power
  #   kick:    kickable_margin (a larger kickable area)
  roles:
    forward: {speed: 1.0, stamina: 0.3, kick: 0.2}
    wide: {speed: 1.0, stamina: 0.5, kick: 0.0}
    midfielder: {speed: 0.3, stamina: 1.0, kick: 0.1}
    defender: {speed: 0.6, stamina: 0.4, kick: 0.0}
