# Why the learned PHC team does not beat the Dummy: the thesis's protocol (5 runs x 10 full
# games against the Dummy) with one learning value changed per series. Measured in
# docs/learning.md ("Ablations"):
#   scripts/experiment.sh --spec config/experiments/ablations.yaml --jobs 2 --kickoff-wait 300
campaign: ablations
description: >
  PHC against the Dummy (baseline) team, 5 runs x 10 full games, with one value of
  config/learning.yaml changed per series.
defaults:
  # The thesis's decision, whatever config/learning.yaml ships: no if-else heuristic, the
  # optimistic start.
  learning: {heuristic_bonus: 0, initial_return: 20}
  runs: 5
  games: 10
  seed: 1
  wss: off
  algorithm: phc
  opponents: [baseline]
  server: fuzzball-server
  server_options:
    half_time: 300
series:
  # As shipped.
  phc: {}
  # Shots offered only where the Dummy shoots (within 22 m), so that hopeless long shots do
  # not pull down the value of the shots that score.
  shot-22m:
    learning: {shoot.max_distance_m: 22}
  # Every candidate starts at Q = 0 instead of an optimistic 20: less trying of candidates
  # that lose the ball.
  init-0:
    learning: {initial_return: 0}
  # Dribbles only within 50 degrees of the path to their goal (2-3 of the 8 directions, not
  # the 5 that do not go back): the team must go forward to reach shooting range.
  dribble-forward:
    learning: {dribble.max_goal_angle_deg: 50}
plots:
  - file: ablations.png
    title: PHC against the Dummy, one learning value changed
    series: [phc, shot-22m, init-0, dribble-forward]
