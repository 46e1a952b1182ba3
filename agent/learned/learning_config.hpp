// config/learning.yaml: what the learned pass / dribble / shoot decision needs:
// the fuzzy variables' ranges, the candidates' geometry, the learner and its parameters,
// the reward constants, where vectors and decision records go, the checkpoint interval and
// the outcome time-out. Every value has a default equal to the shipped file's; loading
// validates and names the file and the key in errors. Environment variables (set by
// `fuzzball-player --learning/--vectors` or by the training scripts) override a few keys.
#pragma once

#include <string>

#include "core/result.hpp"
#include "learning/learner_params.hpp"
#include "agent/baseline_decision.hpp"

namespace fuzzball::agent::learned {

// The range [min, max] over which a variable's fuzzy labels are spread.
struct Range {
    double min = 0.0;
    double max = 1.0;
};

// A safe_margin_cycles at or below this keeps every candidate (the thesis's candidate sets).
inline constexpr int kNoMarginCheck = -100;

struct PassConfig {
    int max_teammate_age_cycles = 10;  // "visible": seen within this many cycles
    double min_distance_m = 3.0;       // nearer receivers are not worth a pass
    double max_distance_m = 40.0;      // a full-power kick does not get much farther
    double clear_line_m = 1.0;         // no opponent this close to the line ball-receiver
    double cone_deg = 45.0;            // full opening of the cone counting opponents
    double cone_beyond_m = 2.0;        // the cone reaches this far beyond the receiver
    int safe_margin_cycles = 2;        // the receiver reaches the ball this much before any opponent
    bool through_passes = false;       // also the pass ahead of him, when it is the better one
    Range opponents{0.0, 2.0};
    Range distance_m{5.0, 35.0};
    Range forward_m{-20.0, 20.0};
};

struct DribbleConfig {
    double cone_deg = 45.0;
    double look_ahead_m = 10.0;        // the cone reaches a point this far away
    double off_pitch_check_m = 5.0;    // skip directions leaving the pitch within this (0: keep all)
    int safe_margin_cycles = 1;        // the dribbler reaches the next kick this much before anyone
    double max_goal_angle_deg = 100.0; // directions farther than this from the goal's are no dribble
    bool unsafe_when_none_safe = false; // no safe direction: offer all (true) or none (false)
    Range opponents{0.0, 2.0};
    Range goal_angle_deg{0.0, 180.0};
    bool field_position = false;       // a third variable: the ball's x (27 states instead of 9)
    Range field_x_m{-35.0, 35.0};
    bool pressure = false;             // one more variable: the nearest opponent's distance
    Range pressure_m{1.0, 9.0};
};

struct ShootConfig {
    double max_distance_m = 40.0;      // shooting is a candidate only nearer the goal than this
    double cone_deg = 15.0;
    double goal_x_m = 55.0;            // target points on the back of the goal
    double point_spacing_m = 2.0;
    int safe_margin_cycles = 1;        // the ball crosses the line this much before anyone reaches it
    Range opponents{0.0, 2.0};
    Range goalie_dy_m{0.0, 8.0};
    Range distance_m{5.0, 35.0};
};

struct RewardConfig {
    double pass_forward_max = 20.0;     // completed pass gaining pass_full_gain_m or more
    double pass_backward_start = 5.0;   // completed pass with no gain (start of both scales)
    double pass_backward_min = -15.0;   // completed pass losing pass_full_gain_m or more
    double pass_full_gain_m = 20.0;
    double pass_intercepted = -30.0;
    double dribble_max = 4.5;           // straight at the goal; times cos(angle to the goal)
    double dribble_lost = -30.0;
    double shoot_goal = 75.0;
    double shoot_lost = -30.0;
    double timeout = 0.0;               // no outcome within outcome_timeout_cycles
    double progress_per_m = 0.0;        // per metre the ball moved toward their goal, still ours
    double lost_depth_extra = 0.0;      // added to a loss at our goal line, in proportion to depth
};

struct LearningConfig {
    std::string file;                   // where it was loaded from ("" for the defaults)
    bool learning = true;               // false: play with frozen vectors, never save
    std::string algorithm = "phc";      // q | phc | wolf | pdwolf
    int labels = 3;
    learning::LearnerParams learner;    // its initialQ is set per activity from initial_return
    double initial_return = 20.0;       // Q(s,a) of every candidate before any learning
    double heuristic_bonus = 0.0;       // added to the if-else decision's own candidate (0: none)
    std::string vectors_dir;            // absolute after loading; "" = do not persist
    std::string decisions_dir;          // absolute after loading; "" = do not record
    int checkpoint_cycles = 600;        // save the vectors this often (0: only at the end)
    int outcome_timeout_cycles = 50;
    unsigned seed = 1;                  // for Selection::Sample; the player adds its unum
    PassConfig pass;
    DribbleConfig dribble;
    ShootConfig shoot;
    RewardConfig rewards;
    // team.yaml's baseline section, not read from learning.yaml: how a pass is played and
    // judged (one pass evaluator for both decisions), and when a pressed player clears.
    BaselineParams team;
};

// Reads and validates a learning.yaml; relative folders are taken from the file's folder.
core::Result<LearningConfig> loadLearningConfig(const std::string& path);

// Applies FUZZBALL_LEARNING (on|off), FUZZBALL_VECTORS_DIR, FUZZBALL_DECISIONS_DIR and
// FUZZBALL_ALGORITHM if set (relative folders: from the working directory).
core::Result<LearningConfig> applyEnvironment(LearningConfig config);

// The learning.yaml a player uses: FUZZBALL_LEARNING_CONFIG if set, else learning.yaml
// next to the team configuration file.
std::string learningConfigPath(const std::string& team_config_file);

}  // namespace fuzzball::agent::learned
