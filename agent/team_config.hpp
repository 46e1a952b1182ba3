// config/team.yaml: which decision the players use, the formation file, client timing, the
// role logic, set plays, the baseline decision and the goalie. Every value has a default
// here equal to the shipped file's; loadTeamConfig validates and names file and key in errors.
#pragma once

#include <istream>
#include <string>

#include "agent/baseline_decision.hpp"
#include "agent/formation.hpp"
#include "core/result.hpp"
#include "skills/body_tackle.hpp"
#include "worldmodel/world_model.hpp"

namespace fuzzball::agent {

struct RoleParams {
    double position_value_weight_cycles = 3.0;  // a perfect fuzzy position value is worth this
    double tie_margin_cycles = 1.0;             // within this, the lower unum goes
    double keep_bonus_cycles = 1.5;             // the current chaser keeps going unless beaten by this
    int max_teammate_age_cycles = 15;           // older teammate estimates do not compete
    // An opponent controls the ball this near our goal (m): a second player presses too, the
    // one who first meets the holder's run straight at our goal at second_presser_run_speed
    // (m/cycle; 0: nobody), and he goes to that meeting point (within second_presser_reach_m).
    double second_presser_goal_dist_m = 30.0;
    double second_presser_run_speed = 0.8;
    double second_presser_reach_m = 0.5;
    // With the ball kickable for an opponent too, behind this x we clear it at once.
    double contested_clear_x = 0.0;
    // A passer names his receiver ("p<unum>"); for this many cycles, or until someone else
    // plays the ball, the receiver goes for it and the passer leaves it to him (0: not said).
    int pass_call_cycles = 0;
};

struct SetPlayParams {
    int taker_wait_cycles = 8;       // the taker waits this long at the ball (teammates get ready)
    int taker_timeout_cycles = 40;   // then anyone near the ball takes it: never a stall
    double clearance_m = 9.65;       // distance kept from the ball in their set plays
};

// Tackling a ball that an opponent is about to play (a successful tackle pushes the ball up
// to 2.7 m/cycle but freezes the tackler for 10 cycles).
struct TackleParams {
    double min_probability = 0.8;  // tackle only when it succeeds at least this often
    // Where a tackle may go through an opponent standing in its line (the referee may call
    // that an unintentional foul: a free kick for them, no card).
    skills::TackleThrough through_opponent = skills::TackleThrough::Never;
};

struct GoalieParams {
    double line_depth_m = 1.5;        // stand this far in front of the goal line on the ball line
    double guard_advance_share = 0.05;  // plus this share of the ball's distance (up to 40 m)
    double guard_max_depth_m = 4.5;   // but never further out than this from the goal line
    double face_ball_within_m = 8.0;  // guard moves shorter than this keep the ball in front
    double face_ball_tolerance_deg = 70.0;  // turning to it first when it is further off
    double max_advance_m = 12.0;      // never further out than this along the ball-goal line
    double leave_goal_margin_cycles = 2.0;  // go for a ball it reaches this much before anyone
    int kick_out_wait_cycles = 20;    // after a catch: wait (teammates spread) before kicking
    double watch_ball_within_m = 35.0;  // narrow view on the ball this near our goal
    int no_recatch_cycles = 10;       // no catch this soon after our own kick
    double rush_within_m = 0.0;       // go for an opponent's ball this near our goal (0: never)
};

// Stamina kept in reserve by each kind of run (the dash power falls below it): above the
// recovery threshold (recover_dec_thr * stamina_max = 2400), the recovery never drops.
struct StaminaParams {
    double chase_reserve = 2600.0;         // going for the ball
    double position_reserve = 4000.0;      // positioning and set-play support
    double goalie_guard_reserve = 2600.0;  // the goalie's guard moves (saves spend everything)
    double urgent_ball_dist_m = 20.0;  // positioning at full power with the ball this near
    double capacity_share = 1.0;       // elsewhere at this share of the affordable power ...
    double min_position_power = 30.0;  // ... but never below this
};

// What we assume of opponents we cannot see all of.
struct OpponentModel {
    // The type of an opponent we were not told the type of: type 0, or the server's type with
    // the highest top speed (the worst case for our passes and chases).
    bool fastest_unknown_type = false;
    // An opponent not seen for a while may have come nearer the ball: his reach (kickable
    // area) grows by this much (m) a cycle since he was seen, for at most 10 cycles.
    double reach_per_age_m = 0.0;
};

struct TeamConfig {
    std::string file;  // where it was loaded from
    std::string decision = "baseline";
    std::string formation_file;  // absolute after loading
    std::string log_level = "warn";
    int server_wait_seconds = 5;  // silence before the player leaves (librcsc's name)
    int see_wait_ms = 30;
    bool announce_kicks = false;  // say where each kick sends the ball
    bool ball_in_claims = true;   // a claim carries the ball we saw this cycle (or kick)
    bool opponents_in_claims = false;  // else the opponents nearest the ball we saw
    bool focus_on_ball = false;   // change_focus keeps the focus point on the ball
    double wide_view_beyond_m = 0.0;  // the wide view with the ball further (0: never)
    double look_at_ball_within_m = 15.0;         // the neck keeps a nearer ball in view
    double chaser_look_at_ball_within_m = 15.0;  // the same for whoever goes for the ball
    RoleParams roles;
    SetPlayParams set_plays;
    TackleParams tackle;
    BaselineParams baseline;
    GoalieParams goalie;
    StaminaParams stamina;
    OpponentModel opponents;
    wm::FullstateParts fullstate;
    Formation formation;
    // Command-line settings of the learned decision (--learning on|off, --vectors DIR); they
    // win over config/learning.yaml and the FUZZBALL_* environment variables.
    std::string learning_mode;  // "", "on" or "off"
    std::string vectors_dir;    // "" or a folder
};

// Reads team.yaml and the formation it names (relative to team.yaml's folder).
core::Result<TeamConfig> loadTeamConfig(const std::string& path);

// The part of loadTeamConfig that reads team.yaml itself, from `in`, errors naming `path`:
// everything but the formation, whose file it only names (formation_file).
core::Result<TeamConfig> readTeamConfig(std::istream& in, const std::string& path);

}  // namespace fuzzball::agent
