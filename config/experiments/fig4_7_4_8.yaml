# Thesis figures 4.7 and 4.8: training against dissimilar teams. 5 runs x 4 games; games 1-2
# against the Dummy team (baseline), then the opponent switches to a dissimilar team for
# games 3-4, so the curves show how the learned vectors carry over (4.7: reward per
# possession, 4.8: goal difference; each series' reward.png and goal_diff.png).
# The second team defaults to `self` (a frozen copy of the learners' vectors at that game);
# give any team's start command instead with --var second_team='COMMAND'.
campaign: fig4_7_4_8
description: >
  Dissimilar-team training: the opponent switches from the Dummy team to a dissimilar team
  after game 2.
vars:
  second_team: self
defaults:
  # The thesis's decision, whatever config/learning.yaml ships: no if-else heuristic, the
  # optimistic start.
  learning: {heuristic_bonus: 0, initial_return: 20}
  runs: 5
  games: 4
  seed: 1
  wss: off
  opponents: [baseline, baseline, '{second_team}']
  server: fuzzball-server
  server_options:
    half_time: 300
series:
  phc:
    algorithm: phc
  q:
    algorithm: q
plots:
  - file: dissimilar.png
    title: Opponent switches after game 2 (Dummy team, then a dissimilar team)
    series: [phc, q]
