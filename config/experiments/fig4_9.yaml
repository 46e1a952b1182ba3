# Thesis figure 4.9: PHC with and without weighted strategy sharing (WSS: fuzzball-wss
# merges the players' vectors between the games of a run), against the Dummy team,
# 5 runs x 10 full games each.
campaign: fig4_9
description: >
  PHC with and without weighted strategy sharing against the Dummy (baseline) team.
defaults:
  # The thesis's decision, whatever config/learning.yaml ships: no if-else heuristic, the
  # optimistic start.
  learning: {heuristic_bonus: 0, initial_return: 20}
  runs: 5
  games: 10
  seed: 1
  algorithm: phc
  opponents: [baseline]
  server: fuzzball-server
  server_options:
    half_time: 300
series:
  phc:
    wss: off
  phc-wss:
    wss: on
plots:
  - file: wss.png
    title: PHC with and without WSS
    series: [phc, phc-wss]
