// See scripted_player.hpp. Formation spots are in the team's own frame (x < 0: own half).
#include "tools/scripted_team/scripted_player.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace fuzzball::tools {

namespace {

using core::PlayMode;
namespace msg = core::msg;

struct Spot {
    double x, y;
};
constexpr std::array<Spot, 11> kFormation{{{-50, 0},
                                           {-35, -20},
                                           {-36, -7},
                                           {-36, 7},
                                           {-35, 20},
                                           {-20, -15},
                                           {-22, 0},
                                           {-20, 15},
                                           {-8, -22},
                                           {-10, 2},
                                           {-8, 22}}};

std::string fmt(const char* pattern, double a, double b = 0.0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, pattern, a, b);
    return buf;
}

}  // namespace

ScriptedPlayer::ScriptedPlayer(int unum, bool goalie, msg::Side side)
    : unum_(unum), goalie_(goalie), side_(side) {}

void ScriptedPlayer::observe(const core::ServerMessage& message) {
    if (auto* sb = std::get_if<msg::SenseBodyMessage>(&message)) {
        time_ = sb->time;
    } else if (auto* see = std::get_if<msg::SeeMessage>(&message)) {
        time_ = see->time;
        if (see->ball && see->ball->dist_m) {
            ball_ = {*see->ball->dist_m, see->ball->dir_deg};
            ball_seen_time_ = see->time;
        }
        const int goal_index = core::field::landmarkIndex(side_ == msg::Side::Left ? "g r" : "g l");
        for (const auto& lm : see->landmarks) {
            if (lm.index == goal_index && lm.dist_m) {
                goal_ = {*lm.dist_m, lm.dir_deg};
                goal_seen_time_ = see->time;
            }
        }
    } else if (auto* hear = std::get_if<msg::HearMessage>(&message)) {
        if (hear->referee && hear->referee->play_mode) play_mode_ = *hear->referee->play_mode;
        if (hear->referee && hear->referee->event == msg::RefereeEvent::Goal) {
            play_mode_ = hear->referee->side == msg::Side::Left ? PlayMode::AfterGoal_L
                                                                : PlayMode::AfterGoal_R;
        }
    } else if (auto* init = std::get_if<msg::InitReply>(&message)) {
        play_mode_ = init->play_mode;
    } else if (auto* pt = std::get_if<msg::ServerParamMessage>(&message)) {
        kickable_m_ = pt->params.kickableArea();
    }
}

bool ScriptedPlayer::moveAllowed() const {
    return play_mode_ == PlayMode::BeforeKickOff || play_mode_ == PlayMode::AfterGoal_L ||
           play_mode_ == PlayMode::AfterGoal_R;
}

std::string ScriptedPlayer::decide() {
    if (play_mode_ == PlayMode::TimeOver) return {};
    if (moveAllowed()) {
        if (moved_in_mode_ == play_mode_) return {};
        moved_in_mode_ = play_mode_;
        const Spot s = kFormation[(unum_ - 1) % 11];
        return fmt("(move %g %g)", s.x, s.y);
    }
    moved_in_mode_ = PlayMode::Null;

    const bool ball_fresh = time_ - ball_seen_time_ <= 2;
    if (!ball_fresh) return "(turn 60)";

    const bool kickable = ball_.dist_m <= kickable_m_ - 0.1;
    if (kickable) {
        if (time_ - goal_seen_time_ <= 5 && goal_.dist_m < 35.0) {
            return fmt("(kick 100 %g)", goal_.dir_deg);
        }
        if (time_ - goal_seen_time_ <= 5) return fmt("(kick 40 %g)", goal_.dir_deg);
        return "(turn 45)";  // look for the goal with the ball at the feet
    }
    // The goalie stays home unless the ball is close; set-play takers: everyone chases,
    // the referee keeps the other team 9.15 m away.
    if (goalie_ && ball_.dist_m > 12.0) {
        return std::abs(ball_.dir_deg) > 10.0 ? fmt("(turn %g)", ball_.dir_deg) : std::string();
    }
    if (std::abs(ball_.dir_deg) > 12.0) return fmt("(turn %g)", ball_.dir_deg);
    return ball_.dist_m > 3.0 ? "(dash 100)" : "(dash 60)";
}

}  // namespace fuzzball::tools
