// TimeRule; see time_rule.hpp.
#include "server/referee/time_rule.hpp"

namespace fuzzball::server {

using core::PlayMode;

void TimeRule::analyse(GameControl& g, RefereeMemory&) {
    const World& w = g.world();
    if (w.mode == PlayMode::BeforeKickOff || w.mode == PlayMode::TimeOver || isStoppedMode(w.mode))
        return;
    const core::ServerParams& sp = w.sp;
    if (sp.half_time <= 0) return;  // a negative half time: the clock never ends the game
    const int half = sp.halfTimeCycles(), extra = sp.extraHalfTimeCycles();
    const int normal_time = half * sp.nr_normal_halfs;
    const int maximum_time = normal_time + extra * sp.nr_extra_halfs;
    const bool drawn = w.teams[0].score == w.teams[1].score;
    auto timeUp = [&](const char* message) {
        g.refereeSay(message);
        g.changePlayMode(PlayMode::TimeOver);
    };
    if (w.time >= maximum_time) {
        if (sp.penalty_shoot_outs && drawn) return;  // PenaltyRule takes over
        timeUp("time_up");
        return;
    }
    if (w.time >= normal_time) {
        const int extra_count = half_count_ + 1 - sp.nr_normal_halfs;
        if (w.teams[0].name.empty() || w.teams[1].name.empty()) {
            timeUp("time_up_without_a_team");
        } else if (sp.golden_goal && !drawn) {
            timeUp("time_up");
        } else if (w.time >= normal_time + extra * extra_count) {
            if (extra_count == 0 && !drawn) {
                timeUp("time_up");
            } else {
                ++half_count_;
                g.refereeSay("time_extended");
                g.callHalfTime(half_count_ % 2 == 0 ? Side::Left : Side::Right, half_count_);
            }
        }
        return;
    }
    if (w.time >= half * (half_count_ + 1)) {
        ++half_count_;
        g.refereeSay("half_time");
        g.callHalfTime(half_count_ % 2 == 0 ? Side::Left : Side::Right, half_count_);
    }
}

}  // namespace fuzzball::server
