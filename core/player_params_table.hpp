// X-macro table of rcssserver 19 player parameters (player::NAME): kind, name, v19 default.
// random_seed -1 means "seed from the clock", as in rcssserver.
#pragma once
// clang-format off
#define FUZZBALL_PLAYER_PARAMS(X) \
    X(Bool, allow_mult_default_type, false, 0) \
    X(Double, catchable_area_l_stretch_max, 1.3, 0) \
    X(Double, catchable_area_l_stretch_min, 1.0, 0) \
    X(Double, dash_power_rate_delta_max, 0.0, 0) \
    X(Double, dash_power_rate_delta_min, 0.0, 0) \
    X(Double, effort_max_delta_factor, -0.004, 0) \
    X(Double, effort_min_delta_factor, -0.004, 0) \
    X(Double, extra_stamina_delta_max, 50.0, 0) \
    X(Double, extra_stamina_delta_min, 0.0, 0) \
    X(Double, foul_detect_probability_delta_factor, 0.0, 0) \
    X(Double, inertia_moment_delta_factor, 25.0, 0) \
    X(Double, kick_power_rate_delta_max, 0.0, 0) \
    X(Double, kick_power_rate_delta_min, 0.0, 0) \
    X(Double, kick_rand_delta_factor, 1.0, 0) \
    X(Double, kickable_margin_delta_max, 0.1, 0) \
    X(Double, kickable_margin_delta_min, -0.1, 0) \
    X(Double, new_dash_power_rate_delta_max, 0.0008, 0) \
    X(Double, new_dash_power_rate_delta_min, -0.0012, 0) \
    X(Double, new_stamina_inc_max_delta_factor, -6000.0, 0) \
    X(Double, player_decay_delta_max, 0.1, 0) \
    X(Double, player_decay_delta_min, -0.1, 0) \
    X(Double, player_size_delta_factor, -100.0, 0) \
    X(Double, player_speed_max_delta_max, 0.0, 0) \
    X(Double, player_speed_max_delta_min, 0.0, 0) \
    X(Int, player_types, 18, 0) \
    X(Int, pt_max, 1, 0) \
    X(Int, random_seed, -1, 0) \
    X(Double, stamina_inc_max_delta_factor, 0.0, 0) \
    X(Int, subs_max, 3, 0)
// clang-format on
