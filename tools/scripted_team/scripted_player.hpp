// The decision rule of one scripted player: chase the ball, kick it toward the opponents'
// goal, take a formation spot before kick-off. No world model on purpose: it reacts to the
// last see message only, so it is predictable and cheap (22 of them cost nothing).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/messages/server_message.hpp"
#include "core/play_mode.hpp"

namespace fuzzball::tools {

class ScriptedPlayer {
public:
    ScriptedPlayer(int unum, bool goalie, core::msg::Side side);

    // Feeds one parsed server message.
    void observe(const core::ServerMessage& message);
    // The commands for this cycle (at most one body command), as datagram text.
    std::string decide();

    core::PlayMode playMode() const { return play_mode_; }
    bool timeOver() const { return play_mode_ == core::PlayMode::TimeOver; }
    int time() const { return time_; }

private:
    struct Polar {
        double dist_m;
        double dir_deg;  // relative to the body (the scripted player never turns its neck)
    };

    bool moveAllowed() const;

    int unum_;
    bool goalie_;
    core::msg::Side side_;
    core::PlayMode play_mode_ = core::PlayMode::BeforeKickOff;
    core::PlayMode moved_in_mode_ = core::PlayMode::Null;
    int time_ = 0;
    int ball_seen_time_ = -1000;
    int goal_seen_time_ = -1000;
    Polar ball_{0.0, 0.0};
    Polar goal_{0.0, 0.0};  // the opponents' goal
    double kickable_m_ = 1.085;
};

}  // namespace fuzzball::tools
