// `(sense_body TIME ...)`: the player's body sensor (reference section 2.7), v15-19. Entries
// introduced in v18 (change_focus count, focus_point) are optional; the values keep the
// message's units (degrees, metres, m/cycle).
#pragma once

#include <optional>

#include "core/messages/common.hpp"
#include "core/result.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core::msg {

enum class Card { None, Yellow, Red };

struct SenseBodyMessage {
    int time = 0;
    ViewQuality view_quality = ViewQuality::High;
    ViewWidth view_width = ViewWidth::Normal;
    double stamina = 0.0;
    double effort = 0.0;
    std::optional<double> capacity;  // v13+
    double speed_m_per_cycle = 0.0;
    double speed_dir_deg = 0.0;  // relative to the head
    double head_angle_deg = 0.0;  // neck relative to the body

    // Cumulative command counters.
    int kick_count = 0;
    int dash_count = 0;
    int turn_count = 0;
    int say_count = 0;
    int turn_neck_count = 0;
    int catch_count = 0;
    int move_count = 0;
    int change_view_count = 0;
    std::optional<int> change_focus_count;  // v18+

    ArmState arm;

    // `(focus (target none|l UNUM|r UNUM) (count N))`: the attentionto target.
    std::optional<Side> focus_side;
    int focus_unum = 0;
    int focus_count = 0;

    int tackle_expires_cycles = 0;
    int tackle_count = 0;

    bool collision_ball = false;
    bool collision_player = false;
    bool collision_post = false;

    int foul_charged_cycles = 0;
    Card card = Card::None;

    // `(focus_point DIST DIR)` (v18+), DIR relative to the head.
    std::optional<double> focus_point_dist_m;
    std::optional<double> focus_point_dir_deg;
};

Result<SenseBodyMessage> parseSenseBody(const Sexp& message);

}  // namespace fuzzball::core::msg
