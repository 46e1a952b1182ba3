# The learned pass / dribble / shoot decision (Wardell 2006, sections 3.5.2, 3.6),
# used by fuzzball-player when config/team.yaml says `decision: learned`. Found next to the
# team configuration (or FUZZBALL_LEARNING_CONFIG). Validated on load: an unknown key, a
# value of the wrong kind or out of range stops the player with an error naming this file
# and the key. Ranges are [min, max] of a state variable; its fuzzy labels (Small / Medium /
# Large for 3) are spread evenly over it and saturate at the ends.

# on: learn during the game and save the vectors; off: frozen vectors, never written.
# (fuzzball-player --learning on|off and FUZZBALL_LEARNING override it.)
learning: on
# q | phc | wolf | pdwolf. The thesis plays PHC (and Q-learning for comparison).
algorithm: phc
# Labels per variable: 3 as in the thesis (27 / 9 / 27 fuzzy states).
labels: 3
# Learner parameters: the thesis's values (section 4.1). With 3 labels and at most 3
# variables alpha * max sum_k mu_k^2 = 0.1 * 5 = 0.5 < 2, so the q update is stable.
learner:
  alpha: 0.1
  gamma: 0.3
  delta: 0.5
  delta_w: 0.2
  delta_l: 0.8
  selection: argmax
# The expected return Q(s,a) every candidate of every activity starts with. A fuzzy state's
# memberships add up to labels^(variables - 1) (9 for pass and shoot, 3 for dribble), so each
# activity's q(k) starts at initial_return over that: the three activities then start level
# and are compared on one reward scale. 0 is neutral: with the if-else heuristic below, an
# untried candidate does not outbid the if-else choice before it has earned it (measured in
# docs/learning.md). The thesis starts at an optimistic 20 (a completed 20 m forward pass),
# so that an untried candidate is tried before one that has disappointed.
initial_return: 0.0
# The if-else decision as a heuristic (heuristically accelerated learning, Bianchi et al.
# 2008): the candidate nearest to what the if-else decision would play (the same receiver,
# goal point or dribble direction) competes with its Q(s,a) plus this bonus, so the team
# starts from the if-else play and departs from it where another candidate has learned a
# value more than the bonus above it. 10 (half a completed forward pass) with the neutral
# start above is the best of the series measured in docs/learning.md. 0: no heuristic (the
# thesis).
heuristic_bonus: 10.0
# Where each player keeps player_NN.yaml (relative to this file; --vectors and
# FUZZBALL_VECTORS_DIR override it). Loaded at the start if present, saved atomically at
# time over, on SIGINT / SIGTERM, when the server goes silent and every checkpoint.
vectors_dir: ../out/vectors
# Where each player appends its possession decisions (player_NN.csv) and writes its
# possession counts at the end (player_NN.possession); "" = not recorded.
# FUZZBALL_DECISIONS_DIR overrides it (scripts/train.sh sets it per game).
decisions_dir: ""
# Checkpoint the vectors every this many cycles (0: only at the end); 600 = one minute of
# play, so a kill loses at most a minute of learning and the save (a few ms) is rare.
checkpoint_cycles: 600
# A possession with no visible outcome after this many cycles ends as "timeout": 50 cycles
# (5 s) is longer than a 40 m pass travels (about 25 cycles) and a dribble kick takes.
outcome_timeout_cycles: 50
# Seed of the generator used only with selection: sample (the player adds its unum).
seed: 1

pass:
  # "Visible": seen within this many cycles (1 s); older positions are guesses.
  max_teammate_age_cycles: 10
  # Receivers nearer than 3 m gain nothing; beyond 40 m a full-power kick (ball_speed_max
  # 3 m/cycle, decay 0.94: 50 m at most) arrives too slow to be controlled before defenders.
  min_distance_m: 3.0
  max_distance_m: 40.0
  # "Clear line": no opponent within 1 m (about his body plus kickable reach) of the line.
  clear_line_m: 1.0
  # The thesis's 45-degree cone from the agent to the teammate; it reaches 2 m beyond him
  # to count the marker standing behind him.
  cone_deg: 45.0
  cone_beyond_m: 2.0
  # Candidate filter from the intercept table of the pass's kick: the receiver must reach the
  # ball at least this many cycles before the fastest opponent (2 = what the if-else decision
  # asks). -100 keeps every receiver on a clear line (the thesis's candidate set).
  safe_margin_cycles: 2
  # true: the candidate for a receiver is the better of the pass to him and the through pass
  # ahead of him (how far ahead and how fast: team.yaml's baseline section, the if-else
  # decision's evaluator); false: only the pass to him (the thesis). Through passes lost 28%
  # of the learned team's passes against 15% without (docs/learning.md). Never to a receiver
  # beyond the offside line. The state variables describe the pass's target.
  through_passes: false
  # Opponents in the cone: labels at 0 / 1 / 2 (two or more is "many").
  opponents: [0, 2]
  # Distance to the teammate: labels at 5 (short), 20 (medium), 35 m (long); passes are
  # between 3 and 40 m, so the outer labels saturate only at the extremes.
  distance_m: [5, 35]
  # Teammate x minus our x: labels at -20 (well back), 0 (square), +20 m (well forward),
  # the same 20 m at which the pass reward saturates.
  forward_m: [-20, 20]

dribble:
  # The thesis's 45-degree cone to a point 10 m away in each of the 8 directions.
  cone_deg: 45.0
  look_ahead_m: 10.0
  # Directions that leave the pitch within 5 m are not candidates (the ball would go out,
  # which the state variables cannot see); 0 keeps all 8.
  off_pitch_check_m: 5.0
  # Only directions within this angle of the path to their goal: 100 keeps the 5 that do not
  # go back (a backward "dribble" gave the ball away slowly: measured in docs/learning.md);
  # 180 keeps all 8, the thesis's set.
  max_goal_angle_deg: 100
  # Only directions whose 3 m dribble kick the dribbler reaches this many cycles before any
  # opponent. -100: no filter.
  safe_margin_cycles: 1
  # When no direction is safe: true offers all of them (the thesis: the player learns from
  # their losses); false offers none, and with no safe pass or shot either the player clears
  # the ball in our half or holds it, as the if-else decision does.
  unsafe_when_none_safe: false
  # Opponents in the cone: 0 / 1 / 2 or more.
  opponents: [0, 2]
  # Angle between the direction and the path to the goal: labels at 0 (straight at it),
  # 90 (perpendicular) and 180 degrees (away), the points where the reward is 4.5 / 0 / -4.5.
  goal_angle_deg: [0, 180]
  # true: a third variable, the ball's x, with labels at -35 (our third), 0 and +35 m (theirs),
  # so a direction can be worth more in one part of the pitch than in another (27 states
  # instead of 9; vectors learned without it do not load with it). false: the thesis's two.
  field_position: false
  field_x_m: [-35, 35]
  # true: one more variable (after the ball's x, if that is on), the distance from the ball
  # to the nearest opponent the player knows, labels at 1 (pressed), 5 and 9 m (free), so a
  # direction can be worth more when nobody is near (x3 states; vectors learned without it
  # do not load with it). false: without it.
  pressure: false
  pressure_m: [1, 9]

shoot:
  # Shooting is a candidate only within 40 m of the goal: a full-power shot from farther
  # arrives slower than 1.5 m/cycle and any goalie catches it.
  max_distance_m: 40.0
  # The thesis's 15-degree cone to each of 7 points on the back of the goal, 2 m apart:
  # (55, 0), (55, +-2), (55, +-4), (55, +-6).
  cone_deg: 15.0
  goal_x_m: 55.0
  point_spacing_m: 2.0
  # Only points a full-power shot reaches this many cycles before any opponent (their goalie
  # included) can get to the ball. -100: every point (the thesis).
  safe_margin_cycles: 1
  # Opponents in the cone: 0 / 1 / 2 or more.
  opponents: [0, 2]
  # |y of the point - y of their goalie| (goalie unseen: assumed at y = 0): labels at 0
  # (at him), 4 and 8 m (beyond his reach: catchable area about 2 m plus a few steps).
  goalie_dy_m: [0, 8]
  # Distance to the point: labels at 5, 20 and 35 m (the shooting range above).
  distance_m: [5, 35]

rewards:
  # Completed pass (thesis 3.5.2): forward from +5 at no gain up to +20 at a 20 m gain (the
  # scale starts at +5, not 0, so a short forward pass never earns less than a short
  # backward one); backward from +5 down to -15 at 20 m back; intercepted -30.
  pass_forward_max: 20.0
  pass_backward_start: 5.0
  pass_backward_min: -15.0
  pass_full_gain_m: 20.0
  pass_intercepted: -30.0
  # Dribble kept: 4.5 * cos(angle to the goal): +4.5 straight at it, 0 perpendicular,
  # -4.5 straight away; losing the ball -30.
  dribble_max: 4.5
  dribble_lost: -30.0
  # Shot: goal +75; the opponents take the ball -30; anything else 0.
  shoot_goal: 75.0
  shoot_lost: -30.0
  # No outcome within outcome_timeout_cycles.
  timeout: 0.0
  # Territory, on top of the activity rewards above (0 and 0: the thesis's rewards). Per
  # metre the ball moved toward their goal between the kick and the outcome while it stays
  # ours (a teammate's or the player's own next touch, our set play, our goal).
  progress_per_m: 0.0
  # Added to a loss (opponents' ball, their set play, their goal) in proportion to how deep in
  # our half the ball was lost: 0 at the half-way line and beyond, all of it at our goal line.
  lost_depth_extra: 0.0
