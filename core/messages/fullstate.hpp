// `(fullstate TIME ...)`: the complete, noise-free world state sent with every sense_body when
// server::fullstate_l/r is on (reference section 2.9), v15-19 (v18+ adds the change_focus
// count and each player's focus_point). Global coordinates for both sides; the score is from
// the receiver's point of view. Units as printed: metres, m/cycle, degrees, except the
// pointing direction of other players, which the server prints in radians (arm_dir_rad).
#pragma once

#include <optional>
#include <vector>

#include "core/messages/common.hpp"
#include "core/play_mode.hpp"
#include "core/result.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core::msg {

struct FullStateBall {
    double x_m = 0.0;
    double y_m = 0.0;
    double vx_m_per_cycle = 0.0;
    double vy_m_per_cycle = 0.0;
};

// `((p SIDE UNUM [g] TYPE) X Y VX VY BODY NECK [ARM_DIST ARM_DIR] [(focus_point D DIR)]
//   (stamina S E R [CAP]) [t|k|f] [r|y])`
struct FullStatePlayer {
    Side side = Side::Left;
    int unum = 0;
    bool goalie = false;
    int type = 0;
    double x_m = 0.0;
    double y_m = 0.0;
    double vx_m_per_cycle = 0.0;
    double vy_m_per_cycle = 0.0;
    double body_deg = 0.0;
    double neck_deg = 0.0;  // relative to the body
    std::optional<double> arm_dist_m;    // while pointing
    std::optional<double> arm_dir_rad;   // relative to the head, in radians as sent
    std::optional<double> focus_point_dist_m;  // v18+
    std::optional<double> focus_point_dir_deg;
    double stamina = 0.0;
    double effort = 0.0;
    double recovery = 0.0;
    std::optional<double> capacity;  // v13+
    bool tackling = false;      // t
    bool kicking = false;       // k
    bool foul_charged = false;  // f
    bool yellow_card = false;   // y
    bool red_card = false;      // r
};

struct FullStateMessage {
    int time = 0;
    PlayMode play_mode = PlayMode::Null;
    // `(pmode goalie_catch_ball_l|r)`: a goalie holds the ball; play_mode is then FreeKick_L/R.
    bool goalie_catch_ball = false;
    ViewQuality view_quality = ViewQuality::High;
    ViewWidth view_width = ViewWidth::Normal;
    // `(count KICK DASH TURN CATCH MOVE TURN_NECK CHANGE_VIEW SAY [CHANGE_FOCUS])`
    int kick_count = 0;
    int dash_count = 0;
    int turn_count = 0;
    int catch_count = 0;
    int move_count = 0;
    int turn_neck_count = 0;
    int change_view_count = 0;
    int say_count = 0;
    std::optional<int> change_focus_count;  // v18+
    ArmState arm;
    int score_our = 0;
    int score_their = 0;
    FullStateBall ball;
    std::vector<FullStatePlayer> players;
};

Result<FullStateMessage> parseFullState(const Sexp& message);

}  // namespace fuzzball::core::msg
