// `(see TIME OBJ...)`: the player's visual sensor (reference section 2.2), parsed into plain
// structs in the message's own units (metres, degrees; distance change in m/cycle, direction
// change in deg/cycle). The world model converts; nothing here does.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/field.hpp"
#include "core/result.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core::msg {

// A named flag or goal: `((f c) DIST DIR [DCHG DIRCHG])`, `((g r) ...)`.
struct SeenLandmark {
    int index = -1;  // core::field::landmarks() index, 0..54
    std::optional<double> dist_m;  // absent only in low quality `(NAME DIR)`
    double dir_deg = 0.0;
    std::optional<double> dist_chg_m;
    std::optional<double> dir_chg_deg;
};

// `(F)` / `(G)`: an unnamed flag or goal within visible_distance outside the view cone.
struct SeenCloseLandmark {
    bool goal = false;
    double dist_m = 0.0;
    double dir_deg = 0.0;
};

// `((b) ...)` or the close `((B) DIST DIR)`.
struct SeenBall {
    bool close = false;  // (B): outside the view cone, within visible_distance
    std::optional<double> dist_m;
    double dir_deg = 0.0;
    std::optional<double> dist_chg_m;
    std::optional<double> dir_chg_deg;
};

// `((p ["TEAM" [UNUM [goalie]]]) DIST DIR [DCHG DIRCHG BODY HEAD] [POINTDIR] [t|k])` or (P).
struct SeenPlayer {
    bool close = false;  // (P)
    std::string team;    // empty when not shown
    int unum = 0;        // 0 when not shown
    bool goalie = false;
    std::optional<double> dist_m;
    double dir_deg = 0.0;
    std::optional<double> dist_chg_m;
    std::optional<double> dir_chg_deg;
    std::optional<double> body_dir_deg;  // relative to the observer's head
    std::optional<double> head_dir_deg;  // relative to the observer's head
    std::optional<double> point_dir_deg;
    bool tackling = false;  // `t`
    bool kicking = false;   // `k`
};

// `((l l|r|t|b) DIST DIR)`.
struct SeenLine {
    field::LineId line = field::LineId::Left;
    std::optional<double> dist_m;
    double dir_deg = 0.0;
};

struct SeeMessage {
    int time = 0;
    std::vector<SeenLandmark> landmarks;
    std::vector<SeenCloseLandmark> close_landmarks;
    std::optional<SeenBall> ball;
    std::vector<SeenPlayer> players;
    std::vector<SeenLine> lines;

    // Number of observed objects (the message's top-level object lists).
    size_t objectCount() const {
        return landmarks.size() + close_landmarks.size() + (ball ? 1 : 0) + players.size() +
               lines.size();
    }
};

Result<SeeMessage> parseSee(const Sexp& message);

}  // namespace fuzzball::core::msg
