# Thesis figure 4.6: PHC trained against a strong team vs against the Dummy team
# (Fuzzball's if-else baseline decision), 5 runs x 10 full games each.
# The strong team is any rcssserver team's start script; it gets "-h HOST -p PORT":
#   scripts/experiment.sh --spec config/experiments/fig4_6.yaml \
#       --var strong_team='/opt/helios-base/start.sh -t Strong'
campaign: fig4_6
description: >
  PHC against a strong team vs PHC against the Dummy (baseline) team.
vars:
  strong_team: null         # required: the strong team's start command
defaults:
  # The thesis's decision, whatever config/learning.yaml ships: no if-else heuristic, the
  # optimistic start.
  learning: {heuristic_bonus: 0, initial_return: 20}
  runs: 5
  games: 10
  seed: 1
  algorithm: phc
  wss: off
  server: fuzzball-server
  server_options:
    half_time: 300
series:
  phc-strong:
    opponents: ['{strong_team}']
  phc-dummy:
    opponents: [baseline]
plots:
  - file: strong_vs_dummy.png
    title: PHC against a strong team vs against the Dummy team
    series: [phc-strong, phc-dummy]
