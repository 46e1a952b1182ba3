# Learner parameters of the fuzzy-state-aggregation learners (learning/).
# These are the thesis's values (Wardell 2006, section 4.1) and equal the built-in
# defaults of fuzzball::learning::LearnerParams (a test keeps the two in step).
# Load with fuzzball::learning::loadLearnerParams(path) or
# `fuzzball-tileworld --config config/learning_defaults.yaml`.
learner:
  # Learning rate of the q-vector update q(k) += alpha * delta_t * mu_k(s,a) (eq. 2.6).
  # The update is stable only while alpha * sum_k mu_k^2 < 2; the largest sum is
  # 13.5 for 3 labels x 4 variables (fine) but 50 for 5 labels x 4 variables, where
  # alpha 0.1 diverges: use alpha < 0.04 there (see docs/experiments.md, "Tileworld").
  alpha: 0.1
  # Discount of the next decision's best Q in the Bellman error (eq. 2.4).
  gamma: 0.3
  # PHC policy step: delta_sa = min(sum_k pi(k) mu_k(s,a), delta / (|A| - 1)) (eq. 3.6),
  # |A| being the domain's number of actions (as in the initial pi, eq. 3.2), however
  # many candidates a decision offers.
  delta: 0.5
  # WoLF-PHC and PD-WoLF step while winning (eqs. 3.10, 3.13) ... WoLF first moves
  # its average policy toward pi, then compares (thesis Table 2); PD-WoLF reads its
  # slopes per fuzzy state and action, saved in the vector file.
  delta_w: 0.2
  # ... and while losing; must be larger than delta_w (Bowling and Veloso: ratio 4).
  delta_l: 0.8
  # Initial q(k) for every fuzzy state (eq. 3.2); optimistic, so the greedy agent
  # explores at first without any explicit exploration.
  initial_q: 20.0
  # How PHC learners pick an action: argmax of Pi(s,a) = sum_k pi q mu (the thesis),
  # or sample in proportion to sum_k pi(k) mu_k(s,a) (the thesis's Table 1).
  # Q-learning is always greedy on Q(s,a).
  selection: argmax
