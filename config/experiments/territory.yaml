# Rewards that see territory: the thesis's protocol (5 runs x 10 full games of PHC against
# the Dummy) with the territory terms of config/learning.yaml's rewards switched on, on top
# of the thesis's activity rewards. Compare with the "phc" series of ablations.yaml (the
# thesis's rewards alone). Measured in docs/learning.md ("Rewards that see territory"):
#   scripts/experiment.sh --spec config/experiments/territory.yaml --jobs 2 --kickoff-wait 300
campaign: territory
description: >
  PHC against the Dummy (baseline) team, 5 runs x 10 full games, with ground gained while the
  ball stays ours rewarded, and losses deep in our half penalised more.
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
  # Half a point per metre gained, losses cost the same anywhere.
  progress-0.5:
    learning: {rewards.progress_per_m: 0.5, rewards.lost_depth_extra: 0}
  # A point per metre; a loss at our goal line costs -60 instead of -30.
  progress-1-depth-30:
    learning: {rewards.progress_per_m: 1.0, rewards.lost_depth_extra: -30}
  # Two points per metre (a 10 m gain earns +20, the best completed pass), the same depth.
  progress-2-depth-30:
    learning: {rewards.progress_per_m: 2.0, rewards.lost_depth_extra: -30}
plots:
  - file: territory.png
    title: PHC against the Dummy, rewards that see territory
    series: [progress-0.5, progress-1-depth-30, progress-2-depth-30]
