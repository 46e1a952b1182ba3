# Thesis figure 4.5: Q-learning vs PHC, both trained against the Dummy team (Fuzzball's
# if-else baseline decision), 5 runs x 10 full games each, vectors reset at each run.
#   scripts/experiment.sh --spec config/experiments/fig4_5.yaml [--jobs N | --engine slurm]
# Format: docs/training.md ("Campaign files"). For a quick look add e.g.
#   --runs 2 --games 2 server::half_time=30
campaign: fig4_5
description: >
  Q-learning vs PHC against the Dummy (baseline) team; reward per possession over games.
defaults:
  # The thesis's decision, whatever config/learning.yaml ships: no if-else heuristic, the
  # optimistic start.
  learning: {heuristic_bonus: 0, initial_return: 20}
  runs: 5
  games: 10
  seed: 1
  wss: off
  opponents: [baseline]
  server: fuzzball-server
  server_options:
    half_time: 300          # 2 x 300 s: the standard 10-minute game
series:
  q:
    algorithm: q
  phc:
    algorithm: phc
plots:
  - file: q_vs_phc.png
    title: Q-learning vs PHC against the Dummy team
    series: [q, phc]
