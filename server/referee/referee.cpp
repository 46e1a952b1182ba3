// Referee: dispatch to the rules in rcssserver's order; see referee.hpp.
#include "server/referee/referee.hpp"

#include "server/referee/catch_rule.hpp"
#include "server/referee/foul_rule.hpp"
#include "server/referee/free_kick_fault_rule.hpp"
#include "server/referee/penalty_rule.hpp"
#include "server/referee/rules.hpp"
#include "server/referee/time_rule.hpp"

namespace fuzzball::server {

Referee::Referee() {
    // rcssserver order: Time, BallStuck, Offside, FreeKick, Touch, Catch, Foul, ...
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
    rules_.push_back(std::make_unique<PenaltyRule>());
}

void Referee::analyse(GameControl& g) {
    if (!g.refereeActive()) return;
    ++memory_.mode_cycles;
    for (auto& r : rules_) r->analyse(g, memory_);
}

void Referee::ballKicked(GameControl& g, const Player& p) {
    if (memory_.last_kick_side != 0 && memory_.last_kick_side != p.side)
        memory_.opponent_touched_since_kick = false;
    memory_.last_kick_side = p.side;
    memory_.last_kick_unum = p.unum;
    memory_.opponent_touched_since_kick = false;
    memory_.last_touch_side = p.side;
    memory_.last_touch_unum = p.unum;
    if (!g.refereeActive()) return;
    for (auto& r : rules_) r->ballKicked(g, memory_, p);
}

void Referee::kickAttempted(GameControl& g, const Player& p) {
    if (!g.refereeActive()) return;
    for (auto& r : rules_) r->kickAttempted(g, memory_, p);
}

void Referee::ballTouched(GameControl& g, const Player& p) {
    if (memory_.last_kick_side != 0 && memory_.last_kick_side != p.side)
        memory_.opponent_touched_since_kick = true;
    memory_.last_touch_side = p.side;
    memory_.last_touch_unum = p.unum;
    if (!g.refereeActive()) return;
    for (auto& r : rules_) r->ballTouched(g, memory_, p);
}

void Referee::ballCaught(GameControl& g, const Player& goalie) {
    if (!g.refereeActive()) return;
    for (auto& r : rules_) r->ballCaught(g, memory_, goalie);
    memory_.last_touch_side = goalie.side;
    memory_.last_touch_unum = goalie.unum;
}

void Referee::ballPunched(GameControl& g, const Player& goalie) {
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
    if (m != core::PlayMode::PlayOn) memory_.last_touch_side = memory_.last_touch_unum = 0;
    for (auto& r : rules_) r->playModeChanged(g, memory_, m);
}

}  // namespace fuzzball::server
