# The learning rate (learning.yaml's learner.alpha): the thesis's protocol (5 runs x 10 full
# games against the Dummy) with the thesis's decision (no if-else heuristic, the optimistic
# start) at alpha 0.1 (as shipped) and at 0.02, where a q-value averages about 50 outcomes
# instead of 10; and PHC against Q-learning and PHC with WSS at 0.02 (the thesis's claims,
# figs 4.5 and 4.9). Measured in docs/learning.md ("The learning rate"):
#   scripts/experiment.sh --spec config/experiments/learning_rate.yaml --jobs 2 --kickoff-wait 300
campaign: learning_rate
description: >
  PHC against the Dummy (baseline) team, 5 runs x 10 full games, the thesis's decision at
  the learning rates 0.1 and 0.02; Q-learning and PHC with WSS at 0.02.
defaults:
  # The thesis's decision, whatever config/learning.yaml ships.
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
  alpha-0.1: {}
  alpha-0.02:
    learning: {learner.alpha: 0.02}
  alpha-0.02-q:
    algorithm: q
    learning: {learner.alpha: 0.02}
  alpha-0.02-wss:
    wss: on
    learning: {learner.alpha: 0.02}
plots:
  - file: learning_rate.png
    title: PHC against the Dummy, learning rates 0.1 and 0.02
    series: [alpha-0.1, alpha-0.02]
  - file: learning_rate_claims.png
    title: At alpha 0.02, PHC vs Q-learning vs PHC with WSS
    series: [alpha-0.02, alpha-0.02-q, alpha-0.02-wss]
