# Why the learned PHC team does not learn over ten games: the thesis's protocol (5 runs x 10
# full games against the Dummy) with the values not measured by the other campaigns:
# exploration by drawing from the policy, and the ball's x as a dribble state variable.
# Measured in docs/learning.md ("Exploration and the ball's x"):
#   scripts/experiment.sh --spec config/experiments/exploration.yaml --jobs 2 --kickoff-wait 300
campaign: exploration
description: >
  PHC against the Dummy (baseline) team, 5 runs x 10 full games: the thesis's decision, the
  same drawing each candidate in proportion to its policy Pi(s,a), and the same with the
  ball's x as a third dribble state variable.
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
  # The thesis's decision with today's skills: the reference for the two below.
  phc: {}
  # The candidate drawn in proportion to Pi(s,a) (eq. 3.1 as a mixed policy), not the
  # argmax: PHC's policy then moves by delta per update, so the play changes as it learns.
  sample:
    learning: {learner.selection: sample}
  # The ball's x as a third dribble variable (27 dribble states instead of 9): a dribble in
  # our third and one in theirs are learned apart.
  field-position:
    learning: {dribble.field_position: true}
plots:
  - file: exploration.png
    title: PHC against the Dummy, exploration and the ball's x
    series: [phc, sample, field-position]
