# The if-else decision as a heuristic (learning.yaml's heuristic_bonus): the thesis's protocol
# (5 runs x 10 full games of PHC against the Dummy) with the bonus that lets the learners
# depart from the if-else play where they have learned better (10), and with one no learned
# value can beat (1000: the if-else play, learned but never departed from), and with the bonus
# of 10 from a neutral start (initial_return 0). Measured in
# docs/learning.md ("The if-else decision as a heuristic"):
#   scripts/experiment.sh --spec config/experiments/heuristic.yaml --jobs 2 --kickoff-wait 300
campaign: heuristic
description: >
  PHC against the Dummy (baseline) team, 5 runs x 10 full games, starting from the if-else
  decision's play with a bonus of 10 (may depart from it) and 1000 (never departs), and with
  10 from Q = 0.
defaults:
  # The optimistic start of the thesis unless a series says otherwise.
  learning: {initial_return: 20}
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
  bonus-10:
    learning: {heuristic_bonus: 10}
  bonus-1000:
    learning: {heuristic_bonus: 1000}
  # The bonus of 10 with every candidate starting at Q = 0 instead of the optimistic 20, so
  # an untried candidate does not outbid the if-else choice before it has been tried.
  bonus-10-init-0:
    learning: {heuristic_bonus: 10, initial_return: 0}
  # The shipped decision with Q-learning and with WSS: the thesis's claims (figs 4.5, 4.9).
  bonus-10-init-0-q:
    algorithm: q
    learning: {heuristic_bonus: 10, initial_return: 0}
  bonus-10-init-0-wss:
    wss: on
    learning: {heuristic_bonus: 10, initial_return: 0}
plots:
  - file: heuristic.png
    title: PHC against the Dummy, starting from the if-else play
    series: [bonus-10, bonus-1000, bonus-10-init-0]
  - file: heuristic_claims.png
    title: The shipped decision (heuristic), PHC vs Q-learning vs PHC with WSS
    series: [bonus-10-init-0, bonus-10-init-0-q, bonus-10-init-0-wss]
