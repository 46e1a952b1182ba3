// Referee: dispatch to the rules in rcssserver's order; see referee.hpp.
#include "server/referee/referee.hpp"

#include <cmath>

#include "core/field.hpp"

#include "server/referee/catch_rule.hpp"
#include "server/referee/foul_rule.hpp"
#include "server/referee/free_kick_fault_rule.hpp"
#include "server/referee/illegal_defense_rule.hpp"
#include "server/referee/keepaway_rule.hpp"
#include "server/referee/penalty_rule.hpp"
#include "server/referee/rules.hpp"
#include "server/referee/time_rule.hpp"

namespace fuzzball::server {

Referee::Referee() {
    // rcssserver order: Time, BallStuck, Offside, FreeKick, Touch, Catch, Foul, IllegalDefense,
    // Keepaway, Penalty
    rules_.push_back(std::make_unique<TimeRule>());
    rules_.push_back(std::make_unique<BallStuckRule>());
    rules_.push_back(std::make_unique<KickOffRule>());
    rules_.push_back(std::make_unique<OffsideRule>());
    // Before SetPlayRule, which turns a taken set piece into play_on.
    rules_.push_back(std::make_unique<FreeKickFaultRule>());
    rules_.push_back(std::make_unique<SetPlayRule>());
    rules_.push_back(std::make_unique<InfringementRule>());
    rules_.push_back(std::make_unique<TouchRule>());
    rules_.push_back(std::make_unique<CatchRule>());
    rules_.push_back(std::make_unique<FoulRule>());
    rules_.push_back(std::make_unique<IllegalDefenseRule>());
    rules_.push_back(std::make_unique<KeepawayRule>());
    rules_.push_back(std::make_unique<PenaltyRule>());
}

void Referee::analyse(GameControl& g) {
    if (!g.refereeActive()) return;
    ++memory_.mode_cycles;
    for (auto& r : rules_) r->analyse(g, memory_);
}

void Referee::noteTouch(const World& w, const Player& p, double accel) {
    // A touch with the ball already past a goal line does not count.
    if (std::abs(w.ball.pos.x()) > core::field::kHalfLength + w.sp.ball_size) return;
    // In one cycle a harder kick wins and a collision never overrides a kick.
    const bool same_cycle_and_harder = memory_.last_touch_time == w.time && memory_.last_touch_accel <= accel;
    if (!same_cycle_and_harder && memory_.last_touch_time >= w.time) return;
    memory_.last_touch_side = p.side;
    memory_.last_touch_unum = p.unum;
    memory_.last_touch_time = w.time;
    memory_.last_touch_accel = accel;
}

void Referee::ballKicked(GameControl& g, const Player& p, double accel) {
    noteTouch(g.world(), p, accel);
    if (!g.refereeActive()) return;
    for (auto& r : rules_) r->ballKicked(g, memory_, p);
}

void Referee::kickAttempted(GameControl& g, const Player& p) {
    if (!g.refereeActive()) return;
    for (auto& r : rules_) r->kickAttempted(g, memory_, p);
}

void Referee::ballTouched(GameControl& g, const Player& p) {
    noteTouch(g.world(), p, 0.0);
    if (!g.refereeActive()) return;
    for (auto& r : rules_) r->ballTouched(g, memory_, p);
}

// rcssserver tells its TouchRef of a catch or a punch as of a touch, before judging it.
void Referee::ballCaught(GameControl& g, const Player& goalie) {
    noteTouch(g.world(), goalie, 0.0);
    if (!g.refereeActive()) return;
    for (auto& r : rules_) r->ballCaught(g, memory_, goalie);
}

void Referee::ballPunched(GameControl& g, const Player& goalie) {
    noteTouch(g.world(), goalie, 0.0);
    if (!g.refereeActive()) return;
    for (auto& r : rules_) r->ballPunched(g, memory_, goalie);
}

void Referee::tackleTaken(GameControl& g, const Player& tackler, bool intentional) {
    if (!g.refereeActive()) return;
    for (auto& r : rules_) r->tackleTaken(g, memory_, tackler, intentional);
}

void Referee::playModeChanged(GameControl& g, core::PlayMode m) {
    memory_.mode_cycles = 0;
    // Nobody has touched the ball in a new set play (TouchRef forgets on every mode but
    // play_on).
    if (m != core::PlayMode::PlayOn) {
        memory_.last_touch_side = Side::Neutral;
        memory_.last_touch_unum = 0;
    }
    for (auto& r : rules_) r->playModeChanged(g, memory_, m);
}

}  // namespace fuzzball::server
