// The trainer's (and online coach's) noise-free view: `(see_global T OBJ...)` every cycle
// with eye on, and the reply `(ok look T OBJ...)` (reference section 9). Global coordinates,
// metres, m/cycle, integer degrees as printed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/messages/common.hpp"
#include "core/result.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core::msg {

struct GlobalGoal {
    Side side = Side::Left;  // (g l) / (g r)
    double x_m = 0.0;
    double y_m = 0.0;
};

struct GlobalBall {
    double x_m = 0.0;
    double y_m = 0.0;
    double vx_m_per_cycle = 0.0;
    double vy_m_per_cycle = 0.0;
};

// `((p "TEAM" UNUM [goalie]) X Y VX VY BODY NECK [POINTDIR] [t|k|f] [r|y])`
struct GlobalPlayer {
    std::string team;
    int unum = 0;
    bool goalie = false;
    double x_m = 0.0;
    double y_m = 0.0;
    double vx_m_per_cycle = 0.0;
    double vy_m_per_cycle = 0.0;
    double body_deg = 0.0;
    double neck_deg = 0.0;  // relative to the body
    std::optional<double> point_dir_deg;
    bool tackling = false;
    bool kicking = false;
    bool foul_charged = false;
    bool yellow_card = false;
    bool red_card = false;
};

struct GlobalView {
    int time = 0;
    std::vector<GlobalGoal> goals;
    std::optional<GlobalBall> ball;
    std::vector<GlobalPlayer> players;
};

struct SeeGlobalMessage {
    GlobalView view;
};

struct LookReply {
    GlobalView view;
};

Result<SeeGlobalMessage> parseSeeGlobal(const Sexp& message);
Result<LookReply> parseLookReply(const Sexp& message);  // (ok look T ...)

}  // namespace fuzzball::core::msg
