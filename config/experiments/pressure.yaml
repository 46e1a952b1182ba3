# Does a dribble learner that knows how near the nearest opponent is learn over ten games, or
# play better? The thesis's protocol (5 runs x 10 full games against the Dummy), the thesis's
# decision and the shipped one (starting from the if-else play), each with and without the
# distance from the ball to the nearest opponent as a dribble state variable.
# Measured in docs/learning.md ("The pressure on the ball"):
#   scripts/experiment.sh --spec config/experiments/pressure.yaml --jobs 2 --kickoff-wait 300
campaign: pressure
description: >
  PHC against the Dummy (baseline) team, 5 runs x 10 full games: the thesis's decision and the
  shipped decision, each with and without the nearest opponent's distance to the ball as a
  dribble state variable.
defaults:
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
  # The thesis's decision (no if-else heuristic, the optimistic start), whatever
  # config/learning.yaml ships.
  phc:
    learning: {heuristic_bonus: 0, initial_return: 20}
  # The same with the pressure variable (27 dribble states instead of 9).
  pressure:
    learning: {heuristic_bonus: 0, initial_return: 20, dribble.pressure: true}
  # The shipped decision: the learners start from the if-else play.
  shipped:
    learning: {heuristic_bonus: 10, initial_return: 0}
  shipped-pressure:
    learning: {heuristic_bonus: 10, initial_return: 0, dribble.pressure: true}
plots:
  - file: pressure.png
    title: PHC against the Dummy, with and without the pressure on the ball
    series: [phc, pressure, shipped, shipped-pressure]
