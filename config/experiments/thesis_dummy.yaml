# The thesis's protocol against the Dummy team in one campaign: PHC, Q-learning and PHC
# with WSS (figures 4.5 and 4.9), 5 runs x 10 full games each. Measured in docs/learning.md:
#   scripts/experiment.sh --spec config/experiments/thesis_dummy.yaml --jobs 2 --kickoff-wait 300
campaign: thesis_dummy
description: >
  PHC, Q-learning and PHC with WSS against the Dummy (baseline) team, 5 runs x 10 full games.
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
  phc:
    algorithm: phc
  q:
    algorithm: q
  phc-wss:
    wss: on
plots:
  - file: q_vs_phc.png
    title: Q-learning vs PHC against the Dummy team
    series: [q, phc]
  - file: wss.png
    title: PHC with and without WSS
    series: [phc, phc-wss]
