# Fuzzball formation: zones of responsibility, kick-off spots and the positioning fuzzy logic
# controller (thesis section 3.5.2, figure 3.6). Team frame: x from our goal line (-52.5) to
# theirs (+52.5), y from the top touch line (-34) to the bottom (+34). Loaded and validated
# by agent/formation.cpp; every error names this file and the key.

flc:
  # Labels of the ball's x {near our goal, mid-field, near their goal}:
  #   near_our_goal   [a, b]    membership 1 up to a, falling to 0 at b
  #   mid_field       [a, b, c] 0 at a, 1 at b, 0 at c
  #   near_their_goal [a, b]    0 up to a, rising to 1 at b
  # Interlocking breakpoints make the three memberships of any x sum to 1.
  ball_labels:
    near_our_goal: [-30.0, 0.0]
    mid_field: [-30.0, 0.0, 30.0]
    near_their_goal: [0.0, 30.0]
  # The same labels for the agent's x.
  agent_labels:
    near_our_goal: [-30.0, 0.0]
    mid_field: [-30.0, 0.0, 30.0]
    near_their_goal: [0.0, 30.0]
  # Which x feeds the agent input: "current" (where the agent stands, as in the thesis) or
  # "home" (the centre of its zone: a fixed posture per player, no feedback).
  agent_input: current
  # Defuzzified output: offset along x (m) from the zone centre for each posture. The rule
  # table is the thesis's: more defensive .. more offensive. Must not decrease.
  posture_offsets_m:
    more_defensive: -12.0
    less_defensive: -6.0
    neutral: 0.0
    less_offensive: 8.0
    more_offensive: 16.0

positioning:
  # Share of the ball's y offset from the zone centre the target follows (0: never, 1: fully).
  ball_y_attraction: 0.3
  # When an opponent is inside the zone and the ball is not ours, stand this far goal-side
  # of him (between him and our goal).
  cover_distance_m: 1.5
  # Only opponents seen within this many cycles are covered.
  cover_max_age_cycles: 10
  # Stay this far behind the offside line.
  onside_margin_m: 1.0
  # Marking (ball not ours): every opponent gets at most one marker, the most dangerous
  # (nearest our goal) first, each the nearest teammate whose zone, grown by
  # mark_zone_margin_m, holds him. The marker stands cover_distance_m from him, goal-side,
  # turned toward the ball by mark_ball_side_share (0: straight goal-side, 1: on the pass line).
  mark_ball_side_share: 0.3
  mark_zone_margin_m: 4.0
  # No two players on one spot: a target closer than this to a teammate who is nearer to it
  # moves away to this distance from him.
  spacing_m: 4.0
  # Getting open while we have the ball: a field player within open_max_ball_dist_m (m) of the
  # ball moves his point by up to open_radius_m (m; 0: never) to the spot a pass from the
  # ball reaches with the widest margin over every opponent (the pass evaluator's margin,
  # counted up to open_margin_cap_cycles), each metre forward worth open_forward_per_m
  # cycles of margin and each metre from his formation point costing open_cost_per_m.
  open_radius_m: 0.0
  open_max_ball_dist_m: 30.0
  open_margin_cap_cycles: 5
  open_forward_per_m: 0.1
  open_cost_per_m: 0.2

defence:
  # The defenders' line while the ball is not ours: the ball's x minus line_behind_ball_m,
  # kept between line_min_x and line_max_x (team frame). All defenders stand on it (an
  # offside trap for attackers in front of it); a marking defender steps out of it only for
  # an opponent within tight_mark_goal_dist_m of our goal.
  line_behind_ball_m: 14.0
  line_min_x: -40.0
  line_max_x: -8.0
  # A ball deeper than that never has the line upfield of it: the line (and with it the
  # midfielders and forwards, who never stand deeper than the line) drops to
  # goal_side_of_ball_m goal-side of the ball, but not below deepest_line_x.
  goal_side_of_ball_m: 2.0
  deepest_line_x: -48.0
  # The rest of the team defends as one block with them: midfielders at least
  # midfield_behind_ball_m goal-side of the ball's x, forwards at most forward_ahead_of_ball_m
  # ahead of it (and nobody deeper than the line).
  midfield_behind_ball_m: 3.0
  # An opponent nearer our goal than this (m) is marked tightly: his marker leaves the line
  # for him (a free shooter there scores).
  tight_mark_goal_dist_m: 25.0
  forward_ahead_of_ball_m: 15.0

# Field players 2..11 (1 is the goalie, positioned by goalie/). role: defender | midfielder |
# forward. zone: centre (x, y) and half sizes; the FLC target is clamped to the zone.
# kickoff: where the player moves before kick-off and after goals (our half: x <= -0.3).
players:
  2:
    role: defender
    zone: {x: -33.0, y: -20.0, half_length: 16.0, half_width: 12.0}
    kickoff: {x: -35.0, y: -20.0}
  3:
    role: defender
    zone: {x: -36.0, y: -7.0, half_length: 14.0, half_width: 10.0}
    kickoff: {x: -37.0, y: -7.0}
  4:
    role: defender
    zone: {x: -36.0, y: 7.0, half_length: 14.0, half_width: 10.0}
    kickoff: {x: -37.0, y: 7.0}
  5:
    role: defender
    zone: {x: -33.0, y: 20.0, half_length: 16.0, half_width: 12.0}
    kickoff: {x: -35.0, y: 20.0}
  6:
    role: midfielder
    zone: {x: -8.0, y: -20.0, half_length: 18.0, half_width: 12.0}
    kickoff: {x: -15.0, y: -20.0}
  7:
    role: midfielder
    zone: {x: -12.0, y: -6.0, half_length: 22.0, half_width: 10.0}
    kickoff: {x: -16.0, y: -6.0}
  8:
    role: midfielder
    zone: {x: -12.0, y: 6.0, half_length: 22.0, half_width: 10.0}
    kickoff: {x: -16.0, y: 6.0}
  9:
    role: midfielder
    zone: {x: -8.0, y: 20.0, half_length: 18.0, half_width: 12.0}
    kickoff: {x: -15.0, y: 20.0}
  10:
    role: forward
    zone: {x: 18.0, y: -8.0, half_length: 20.0, half_width: 14.0}
    kickoff: {x: -6.0, y: -10.0}
  11:
    role: forward
    zone: {x: 18.0, y: 8.0, half_length: 20.0, half_width: 14.0}
    kickoff: {x: -0.6, y: 0.0}
