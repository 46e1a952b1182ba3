// PenaltyRule; see penalty_rule.hpp. Follows rcssserver's PenaltyRef step by step.
#include "server/referee/penalty_rule.hpp"

#include <cmath>
#include <limits>

#include "core/field.hpp"
#include "server/referee/modes.hpp"

namespace fuzzball::server {

using core::PlayMode;
namespace f = core::field;

namespace {

bool isSetup(PlayMode m) { return m == PlayMode::PenaltySetup_L || m == PlayMode::PenaltySetup_R; }
bool isReady(PlayMode m) { return m == PlayMode::PenaltyReady_L || m == PlayMode::PenaltyReady_R; }
bool isTaken(PlayMode m) { return m == PlayMode::PenaltyTaken_L || m == PlayMode::PenaltyTaken_R; }
bool isResult(PlayMode m) {
    return m == PlayMode::PenaltyMiss_L || m == PlayMode::PenaltyMiss_R ||
           m == PlayMode::PenaltyScore_L || m == PlayMode::PenaltyScore_R;
}

bool inCircle(const core::Vec2& c, double r, const core::Vec2& p) { return (p - c).norm() <= r; }

core::Vec2 onCircle(const core::Vec2& c, double r, const core::Vec2& p) {
    const core::Vec2 rel = p - c;
    return rel.norm() < core::kEps ? c + core::Vec2(r, 0.0) : core::Vec2(c + rel.normalized() * r);
}

// The ball crossed the goal line of `goal_side` between the posts since `prev`.
bool crossedGoalLine(const World& w, Side goal_side, const core::Vec2& prev) {
    const core::Vec2 b = w.ball.pos;
    const double gx = f::kHalfLength + w.sp.ball_size;
    const double half_goal = w.sp.goal_width / 2.0 + f::kGoalPostRadius;
    if (prev.x() == b.x() || std::abs(b.x()) <= gx || std::abs(prev.x()) > gx) return false;
    if (sign(goal_side) * b.x() >= 0) return false;
    const double x = gx * -sign(goal_side);
    const double y = prev.y() + (b.y() - prev.y()) * (x - prev.x()) / (b.x() - prev.x());
    return std::abs(y) <= half_goal;
}

}  // namespace

bool isPenaltyMode(PlayMode m) { return isSetup(m) || isReady(m) || isTaken(m) || isResult(m); }

void PenaltyRule::start(GameControl& g) {
    const World& w = g.world();
    const core::ServerParams& sp = w.sp;
    const bool over = (sp.half_time < 0 && sp.nr_normal_halfs + sp.nr_extra_halfs == 0) ||
                      (sp.half_time >= 0 && w.time >= sp.halfTimeCycles() * sp.nr_normal_halfs +
                                                          sp.extraHalfTimeCycles() * sp.nr_extra_halfs);
    if (started_ || !sp.penalty_shoot_outs || w.mode == PlayMode::BeforeKickOff ||
        w.teams[0].score != w.teams[1].score || !over)
        return;
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    physics::Rng rng = w.noise(Noise::Penalty, -1, 0);
    field_side_ = coin(rng) < 0.5 ? Side::Left : Side::Right;
    if (w.penalty_goal != Side::Neutral) field_side_ = w.penalty_goal;
    g.refereeSay(field_side_ == Side::Left ? "penalty_onfield_l" : "penalty_onfield_r");
    // nextKick() switches sides first, so this is the opposite of the first taker.
    taker_side_ = coin(rng) < 0.5 ? Side::Left : Side::Right;
    if (w.penalty_first != Side::Neutral) taker_side_ = opposite(w.penalty_first);
    // The keeper defending the penalty goal starts near it.
    const core::Vec2 keeper_spot(-sign(field_side_) * (f::kHalfLength - 10.0), 10.0);
    for (const Player& p : w.players)
        if (p.enabled && p.goalie && p.side == opposite(field_side_))
            g.movePlayer(World::index(p.side, p.unum), keeper_spot);
    nextKick(g);
    started_ = true;
}

void PenaltyRule::nextKick(GameControl& g) {
    const World& w = g.world();
    taker_side_ = opposite(taker_side_);
    // Out of any goalie's hands (the first kick included: the shoot-out starts with it loose).
    g.placeLooseBall(Side::Neutral, core::Vec2(-sign(field_side_) * (f::kHalfLength - w.sp.pen_dist_x), 0.0));
    g.changePlayMode(sided(PlayMode::PenaltySetup_L, taker_side_));
}

void PenaltyRule::analyse(GameControl& g, RefereeMemory&) {
    start(g);
    const World& w = g.world();
    const PlayMode pm = w.mode;
    if (isPenaltyMode(pm)) {
        if (time_over_) {
            g.changePlayMode(PlayMode::TimeOver);
        } else {
            bool left_ok = playersPlaced(w, Side::Left), right_ok = playersPlaced(w, Side::Right);
            if (w.sp.pen_coach_moves_players && (isReady(pm) || isTaken(pm))) {
                if (!left_ok) placePlayers(g, Side::Left);
                if (!right_ok) placePlayers(g, Side::Right);
                left_ok = right_ok = true;
            }
            if (timer_ == 0) handleTimeout(g, left_ok, right_ok);
            else if (timer_ > 0) handleTimer(g, left_ok, right_ok);
        }
    }
    prev_ball_ = w.ball.pos;
}

void PenaltyRule::handleTimeout(GameControl& g, bool left_ok, bool right_ok) {
    const World& w = g.world();
    const PlayMode pm = w.mode;
    if (w.sp.pen_coach_moves_players && isSetup(pm)) {
        if (!left_ok) placePlayers(g, Side::Left);
        if (!right_ok) placePlayers(g, Side::Right);
        left_ok = right_ok = true;
    }
    if (isResult(pm)) {
        nextKick(g);
    } else if (left_ok && right_ok) {
        if (isSetup(pm)) g.changePlayMode(sided(PlayMode::PenaltyReady_L, taker_side_));
        else if (isTaken(pm) || isReady(pm)) miss(g, taker_side_);  // time is up: missed
    } else {
        const bool taker_ok = taker_side_ == Side::Left ? left_ok : right_ok;
        foul(g, taker_ok ? opposite(taker_side_) : taker_side_);
    }
}

void PenaltyRule::handleTimer(GameControl& g, bool left_ok, bool right_ok) {
    const World& w = g.world();
    const PlayMode pm = w.mode;
    --timer_;
    if (isResult(pm)) {
        g.placeBall(taker_side_, w.ball.pos);  // the ball stays where it is
        return;
    }
    if (left_ok && right_ok) {
        if (crossedGoalLine(w, field_side_, prev_ball_)) {
            if (isTaken(pm)) score(g, taker_side_);
            g.placeBall(field_side_, w.ball.pos);
        } else if (std::abs(w.ball.pos.x()) > f::kHalfLength + w.sp.ball_size ||
                   std::abs(w.ball.pos.y()) > f::kHalfWidth + w.sp.ball_size) {
            g.placeBall(field_side_, w.ball.pos);
            if (isTaken(pm)) miss(g, taker_side_);
        }
    } else if (isReady(pm) || isTaken(pm)) {
        if (w.sp.pen_coach_moves_players) {
            if (!left_ok) placePlayers(g, Side::Left);
            if (!right_ok) placePlayers(g, Side::Right);
        } else {
            const bool taker_ok = taker_side_ == Side::Left ? left_ok : right_ok;
            foul(g, taker_ok ? opposite(taker_side_) : taker_side_);
        }
    }
}

void PenaltyRule::ballCaught(GameControl& g, RefereeMemory&, const Player& catcher) {
    const World& w = g.world();
    if (!isPenaltyMode(w.mode)) return;
    if (isTaken(w.mode)) {
        if (catcher.side == taker_side_) foul(g, taker_side_);  // the taker's own keeper
        else if (!inPenaltyArea(field_side_, w.ball.pos, w.sp.ball_size)) foul(g, opposite(taker_side_));
        else miss(g, taker_side_);  // a legal save
    } else if (isReady(w.mode)) {
        foul(g, catcher.side);
    }
    g.placeLooseBall(Side::Neutral, w.ball.pos);
}

void PenaltyRule::ballKicked(GameControl& g, RefereeMemory&, const Player& kicker) {
    const World& w = g.world();
    const PlayMode pm = w.mode;
    if (!isPenaltyMode(pm)) return;
    const int index = World::index(kicker.side, kicker.unum);
    if (w.ball_holder >= 0) {
        // kicked and caught in the same cycle: nothing to judge
    } else if (isSetup(pm)) {
        foul(g, kicker.side);
    } else if (!w.sp.pen_allow_mult_kicks && isTaken(pm) && kicker.side == taker_side_) {
        foul(g, taker_side_);
    } else if (isReady(pm) || isTaken(pm)) {
        if (isReady(pm) && kicker.side == taker_side_ && taken(taker_side_).count(kicker.unum)) {
            foul(g, taker_side_);  // this player has had his kick
        } else if (last_taker_ >= 0 && w.players[last_taker_].side == taker_side_ && last_taker_ != index) {
            foul(g, taker_side_);  // a second player of the taker's team
        } else if (kicker.side != taker_side_ && !kicker.goalie) {
            foul(g, opposite(taker_side_));  // a defending field player
        } else {
            last_taker_ = index;
        }
    }
    if (w.mode == PlayMode::PenaltyReady_L || w.mode == PlayMode::PenaltyReady_R) {
        const Side side = w.mode == PlayMode::PenaltyReady_L ? Side::Left : Side::Right;
        taken(side).insert(kicker.unum);
        if (taken(side).size() == 11) taken(side).clear();
        g.changePlayMode(sided(PlayMode::PenaltyTaken_L, side));
    } else if (!isTaken(w.mode)) {
        g.placeBall(field_side_, w.ball.pos);  // a kick that was not allowed does not count
    }
}

void PenaltyRule::playModeChanged(GameControl& g, RefereeMemory&, PlayMode pm) {
    const core::ServerParams& sp = g.world().sp;
    if (isSetup(pm)) {
        last_taker_ = -1;
        timer_ = sp.pen_setup_wait;
    } else if (isReady(pm)) {
        last_taker_ = -1;
        timer_ = sp.pen_ready_wait;
    } else if (isTaken(pm)) {
        timer_ = sp.pen_taken_wait;
    } else if (isResult(pm)) {
        last_taker_ = -1;
        timer_ = sp.pen_before_setup_wait;
    } else {
        last_taker_ = -1;
    }
}

void PenaltyRule::score(GameControl& g, Side side) {
    g.changePlayMode(sided(PlayMode::PenaltyScore_L, side));
    g.recordPenaltyKick(side, true);
    ++kicks_;
    checkResult(g);
}

void PenaltyRule::miss(GameControl& g, Side side) {
    g.changePlayMode(sided(PlayMode::PenaltyMiss_L, side));
    g.recordPenaltyKick(side, false);
    ++kicks_;
    checkResult(g);
}

void PenaltyRule::foul(GameControl& g, Side side) {
    g.refereeSay(side == Side::Left ? "penalty_foul_l" : "penalty_foul_r");
    // A foul by the taker's team is a miss, by the defenders a goal.
    if (side == taker_side_) miss(g, taker_side_);
    else score(g, opposite(side));
}

void PenaltyRule::checkResult(GameControl& g) {
    const World& w = g.world();
    const core::ServerParams& sp = w.sp;
    const int l = w.teams[0].pen_score, r = w.teams[1].pen_score;
    if (kicks_ > 2 * (sp.pen_max_extra_kicks + sp.pen_nr_kicks)) {
        if (sp.pen_random_winner) {
            physics::Rng rng = w.noise(Noise::Penalty, -1, 1);
            const bool left = std::uniform_real_distribution<double>(0.0, 1.0)(rng) < 0.5;
            g.refereeSay(left ? "penalty_winner_l" : "penalty_winner_r");
            g.setPenaltyWinner(left ? Side::Left : Side::Right);
        } else {
            g.refereeSay("penalty_draw");
        }
        time_over_ = true;
    } else if (kicks_ > 2 * sp.pen_nr_kicks) {
        if (kicks_ % 2 == 0 && l != r) {
            g.refereeSay(l > r ? "penalty_winner_l" : "penalty_winner_r");
            time_over_ = true;
        }
    } else {
        // Can one side not catch up any more with the kicks it has left?
        const int left_kicks = sp.pen_nr_kicks - kicks_ / 2;
        int max_l = l + left_kicks, max_r = r + left_kicks;
        if (kicks_ % 2 == 1) (taker_side_ == Side::Left ? max_l : max_r) -= 1;
        if (max_l < r) {
            g.refereeSay("penalty_winner_r");
            // rcssserver ends at once here (for the left winner only one cycle later).
            g.changePlayMode(PlayMode::TimeOver);
        } else if (max_r < l) {
            g.refereeSay("penalty_winner_l");
            time_over_ = true;
        }
    }
}

bool PenaltyRule::playersPlaced(const World& w, Side side) const {
    const PlayMode pm = w.mode;
    if (isResult(pm)) return true;
    int outside = 0;
    const Player* outside_player = nullptr;
    const Player* goalie = nullptr;
    for (const Player& p : w.players) {
        if (!p.enabled || p.side != side) continue;
        if (p.goalie) {
            goalie = &p;
            continue;
        }
        if (!inCircle(core::Vec2::Zero(), f::kCenterCircleRadius - p.body.type->player_size, p.body.pos)) {
            ++outside;
            outside_player = &p;
        }
    }
    if (!goalie) return false;
    bool ok = true;
    const core::Vec2 gp = goalie->body.pos;
    if (side == taker_side_) {
        if (outside == 0) {
            // the goalie takes the kick (or the taker stands in the circle)
            if (isSetup(pm) && (gp - w.ball.pos).norm() <= 2.0) outside_player = goalie;
        } else if (std::abs(gp.x()) < f::kHalfLength - 1.5 ||
                   std::abs(gp.y()) < f::kPenaltyAreaHalfWidth - 1.5) {
            ok = false;  // the taker team's keeper waits beside the field
        } else if (outside > 1) {
            ok = false;
        } else if (isSetup(pm) && outside_player && (outside_player->body.pos - w.ball.pos).norm() > 2.0) {
            ok = false;
        }
    } else {
        if (!isTaken(pm) && (std::abs(gp.x()) < f::kHalfLength - w.sp.pen_max_goalie_dist_x ||
                             std::abs(gp.y()) > w.sp.goal_width / 2.0))
            ok = false;
        if (outside != 0) ok = false;
    }
    if (ok && outside_player && isSetup(pm) && side == taker_side_ && taken(side).count(outside_player->unum))
        ok = false;
    return ok;
}

void PenaltyRule::placePlayers(GameControl& g, Side side) {
    if (side == taker_side_) placeTakerTeam(g);
    else placeOtherTeam(g);
}

const Player* PenaltyRule::candidateTaker(const World& w) const {
    const Player* candidate = nullptr;
    const Player* goalie = nullptr;
    double best = std::numeric_limits<double>::max();
    for (const Player& p : w.players) {
        if (!p.enabled || p.side != taker_side_ || taken(taker_side_).count(p.unum)) continue;
        if (p.goalie) {
            goalie = &p;
            continue;
        }
        const double d = (p.body.pos - w.ball.pos).squaredNorm();
        if (d < best) {
            best = d;
            candidate = &p;
        }
    }
    return candidate ? candidate : goalie;
}

void PenaltyRule::placeTakerTeam(GameControl& g) {
    const World& w = g.world();
    const bool kicked = isTaken(w.mode);
    const Player* taker = last_taker_ >= 0 ? &w.players[last_taker_] : candidateTaker(w);
    const core::Vec2 wait_b(-sign(field_side_) * (f::kHalfLength + 2.0), 25.0);
    const core::Vec2 wait_t(-sign(field_side_) * (f::kHalfLength + 2.0), -25.0);
    for (const Player& p : w.players) {
        if (!p.enabled || p.side != taker_side_) continue;
        const int index = World::index(p.side, p.unum);
        const core::Vec2& pos = p.body.pos;
        if (&p == taker) {
            if (!kicked && (pos - w.ball.pos).norm() > 2.0)
                g.movePlayer(index, onCircle(w.ball.pos, 2.0, pos));
        } else if (p.goalie) {
            const core::Vec2 c = pos.y() > 0.0 ? wait_b : wait_t;
            if (!inCircle(c, 2.0, pos)) g.movePlayer(index, onCircle(c, 2.0, pos));
        } else {
            const double r = f::kCenterCircleRadius - p.body.type->player_size;
            if (!inCircle(core::Vec2::Zero(), r, pos))
                g.movePlayer(index, onCircle(core::Vec2::Zero(), r, pos));
        }
    }
}

void PenaltyRule::placeOtherTeam(GameControl& g) {
    const World& w = g.world();
    const bool kicked = isTaken(w.mode);
    const double line = -sign(field_side_) * (f::kHalfLength - w.sp.pen_max_goalie_dist_x);
    for (const Player& p : w.players) {
        if (!p.enabled || p.side == taker_side_) continue;
        const int index = World::index(p.side, p.unum);
        const core::Vec2& pos = p.body.pos;
        if (p.goalie) {
            if (kicked) continue;
            if (field_side_ == Side::Left && pos.x() - line > 0.0)
                g.movePlayer(index, core::Vec2(line - 1.5, 0.0));
            if (field_side_ == Side::Right && pos.x() - line < 0.0)
                g.movePlayer(index, core::Vec2(line + 1.5, 0.0));
        } else {
            const double r = f::kCenterCircleRadius - p.body.type->player_size;
            if (!inCircle(core::Vec2::Zero(), r, pos))
                g.movePlayer(index, onCircle(core::Vec2::Zero(), r, pos));
        }
    }
}

}  // namespace fuzzball::server
