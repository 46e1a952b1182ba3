// See illegal_defense_rule.hpp.
#include "server/referee/illegal_defense_rule.hpp"

#include <cmath>

#include "core/field.hpp"
#include "server/referee/modes.hpp"
#include "server/referee/penalty_rule.hpp"

namespace fuzzball::server {

using core::PlayMode;
namespace f = core::field;

namespace {
// Where rcssserver puts the ball for the free kick against `side`: the penalty spot's x.
constexpr double kFreeKickX = 41.5;
}  // namespace

void IllegalDefenseRule::ballKicked(GameControl& g, RefereeMemory&, const Player& p) {
    const World& w = g.world();
    if (w.sp.illegal_defense_number == 0) return;
    // A second team's kick in the same cycle (or any kick after that) leaves nobody.
    if (last_kick_time_ == w.time && (p.side != last_kicker_side_ || last_kicker_side_ == Side::Neutral)) {
        last_kicker_side_ = Side::Neutral;
        return;
    }
    last_kick_time_ = w.time;
    last_kicker_side_ = p.side;
}

int IllegalDefenseRule::countInZone(const World& w, Side side) const {
    // The ball in `side`'s half (x < 0 for the left team), the opponents the last to kick.
    if (last_kicker_side_ != opposite(side) || w.ball.pos.x() * sign(side) >= 0.0) return 0;
    const double line_x = -sign(side) * (f::kHalfLength - w.sp.illegal_defense_dist_x);
    const double half_width = w.sp.illegal_defense_width * 0.5;
    int n = 0;
    for (const Player& p : w.players) {
        if (!p.enabled || p.side != side) continue;
        if (p.body.pos.x() * sign(side) < line_x * sign(side) && std::abs(p.body.pos.y()) < half_width) ++n;
    }
    return n;
}

void IllegalDefenseRule::judge(GameControl& g, Side side, int& run) {
    const World& w = g.world();
    run = countInZone(w, side) >= w.sp.illegal_defense_number ? run + 1 : 0;
    if (run < w.sp.illegal_defense_duration) return;
    run = 0;
    g.placeLooseBall(opposite(side), core::Vec2(-sign(side) * kFreeKickX, 0.0));
    g.changePlayMode(sided(PlayMode::IllegalDefense_L, side));
}

void IllegalDefenseRule::analyse(GameControl& g, RefereeMemory&) {
    const World& w = g.world();
    // The wait after a call is InfringementRule's.
    if (w.sp.illegal_defense_number == 0 || isPenaltyMode(w.mode) || w.mode != PlayMode::PlayOn) return;
    // The ball is in one half: at most one side counts in an analysis.
    judge(g, Side::Left, left_run_);
    judge(g, Side::Right, right_run_);
}

}  // namespace fuzzball::server
