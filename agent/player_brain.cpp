// See player_brain.hpp.
#include "agent/player_brain.hpp"

#include <algorithm>
#include <variant>

#include <spdlog/fmt/fmt.h>

#include "agent/ball_fallback.hpp"
#include "agent/ball_roles.hpp"
#include "agent/formation.hpp"
#include "agent/get_open.hpp"
#include "agent/marking.hpp"
#include "core/messages/team_say.hpp"
#include "skills/body_ball.hpp"
#include "skills/body_intercept.hpp"
#include "skills/body_move.hpp"
#include "skills/body_tackle.hpp"
#include "skills/neck_view.hpp"

namespace fuzzball::agent {

using core::Vec2;

PlayerBrain::PlayerBrain(const AgentSetup& setup, const core::msg::InitReply& init,
                         std::unique_ptr<Decision> decision)
    : AgentBase(setup, init), decision_(std::move(decision)),
      flc_(setup.config.formation.flc()), set_plays_(config()) {}

void PlayerBrain::onShutdown(ShutdownReason reason) { decision_->shutdown(reason); }

void PlayerBrain::act(ActionEffector& out) {
    const skills::WorldView& w = view();
    DecisionContext ctx{w, events()};
    decision_->observe(ctx);
    const PlaySituation s = situation();
    std::optional<skills::BodyCommand> body;
    switch (s.kind) {
        case Situation::BeforeKickOff:
            setActivity("kickoff_position");
            chasing_ = false;
            body = set_plays_.beforeKickOff(w);
            break;
        case Situation::PlayOn:
            body = openPlay(ctx);
            break;
        case Situation::KickOff:
        case Situation::KickIn:
        case Situation::FreeKick:
        case Situation::CornerKick:
        case Situation::GoalKick: {
            chasing_ = false;
            // Our goal kick and the free kick after our goalie's catch are the goalie's.
            const bool goalie_ball =
                s.ours && (s.kind == Situation::GoalKick ||
                           (s.kind == Situation::FreeKick && w.ball.known && w.ball.pos.x() < -36.0 &&
                            std::abs(w.ball.pos.y()) < 20.5));
            if (s.ours && !goalie_ball && set_plays_.isTaker(w, events())) {
                setActivity("setplay_take");
                body = set_plays_.take(w, events(), flc_);
            } else {
                setActivity("setplay_support");
                body = set_plays_.support(w, s, flc_, offsideLine());
            }
            break;
        }
        case Situation::Infringement:
            chasing_ = false;
            setActivity("setplay_support");
            body = set_plays_.support(w, s, flc_, offsideLine());
            break;
        default:
            setActivity("idle");
            break;
    }
    if (body) out.setBody(*body);
    if (!say_.empty()) out.say(say_);
    say_.clear();
    const core::msg::ViewWidth width = worldModel().viewWidth();
    const double look_within =
        chasing_ ? config().chaser_look_at_ball_within_m : config().look_at_ball_within_m;
    out.setNeck(skills::neckScan(w, skills::bodyAfter(w, body), 2, skills::seePeriodCycles(width),
                                 look_within));
    // Synch see: the normal view (a see every second cycle), wide with the ball far.
    if (auto v = skills::changeViewTo(skills::viewFor(w, config().wide_view_beyond_m), width)) out.setView(*v);
}

PlayerBrain::Claim PlayerBrain::heardClaim() const {
    Claim best;
    for (const auto& h : worldModel().heardThisCycle()) {
        if (h.sender != core::msg::HearSender::Teammate) continue;
        const std::optional<int> said = core::msg::decodeClaim(h.text);
        if (!said) continue;
        const int cycles = std::max(0, *said - 1);  // said last cycle
        if (cycles < best.cycles) best = {h.unum, cycles};
    }
    return best;
}

int PlayerBrain::heardPass() const {
    for (const auto& h : worldModel().heardThisCycle()) {
        if (h.sender != core::msg::HearSender::Teammate) continue;
        if (const std::optional<int> to = core::msg::decodePass(h.text)) return *to;
    }
    return 0;
}

int PlayerBrain::passCall(const DecisionContext& ctx) {
    const int window = config().roles.pass_call_cycles;
    if (window <= 0) return 0;
    const int t = ctx.view.time;
    if (heardPass() == ctx.view.unum) pass_heard_time_ = t;
    // Someone took the ball after the call: it is over.
    auto taken_since = [&](int since) {
        return (ctx.events.owner == BallOwner::Teammate || ctx.events.owner == BallOwner::Opponent) &&
               ctx.events.owner_since > since;
    };
    if (t - pass_heard_time_ <= window && !taken_since(pass_heard_time_)) return 1;
    if (t - pass_sent_time_ <= window && !taken_since(pass_sent_time_ + 1)) return -1;
    return 0;
}

std::optional<skills::BodyCommand> PlayerBrain::searchBall() {
    setActivity("search");
    return skills::turnCommand(core::deg2rad(60.0));
}

std::optional<skills::BodyCommand> PlayerBrain::openPlay(DecisionContext& ctx) {
    const skills::WorldView& w = ctx.view;
    if (!w.ball.known || w.ball.pos_age_cycles > 30) {
        chasing_ = false;
        return searchBall();
    }
    // Just took a set play: no second touch before someone else plays the ball.
    const bool just_took = w.time - set_plays_.lastTakeTime() < 20 &&
                           ctx.events.owner_since <= set_plays_.lastTakeTime();
    if (w.ballKickable(0.05) && !just_took) {
        chasing_ = true;
        say_ = core::msg::encodeClaim(0);  // the ball is mine: nobody else needs to come
        return ballAction(ctx);
    }
    committed_.reset();
    if (auto t = contestBall(w)) return t;
    const int call = passCall(ctx);
    const ChaseJudgement j = judgeChase(w, config().roles, chasing_ || call > 0);
    const bool second = call == 0 && !j.chase && secondPresser(w, j);
    bool chase = (j.chase || second || call > 0) && call >= 0 && !just_took;
    // Views differ (noise, teammates out of sight): the chasers announce their intercept
    // cycles, and the one that hears a better claim gives way (ties to the lower number).
    const Claim claim = heardClaim();
    if (chase && !second && call == 0 && claim.unum > 0) {
        const double tie = config().roles.tie_margin_cycles;
        if (claim.cycles + tie < j.self_cycles ||
            (std::abs(claim.cycles - j.self_cycles) <= tie && claim.unum < w.unum))
            chase = false;
    }
    // Only the first chaser keeps the chase's bonus next cycle: a second presser who took it
    // would rate himself first, hear the first chaser's claim, give way, and so flip between
    // pressing and positioning every cycle.
    chasing_ = chase && !second;
    if (chase && second) {
        setActivity("block");
        return blockRun(w);
    }
    if (chasing_) {
        setActivity("chase");
        say_ = core::msg::encodeClaim(j.self_cycles);
        return skills::interceptCommand(w, config().stamina.chase_reserve);
    }
    const bool ball_ours = ctx.events.owner == BallOwner::Self ||
                           ctx.events.owner == BallOwner::Teammate;
    return position(ball_ours);
}

bool PlayerBrain::secondPresser(const skills::WorldView& w, const ChaseJudgement& j) {
    const RoleParams& p = config().roles;
    if (w.intercepts().opponentCycles() > 1 ||
        (w.ball.pos - skills::WorldView::ourGoal()).norm() >= p.second_presser_goal_dist_m)
        return false;
    const DribbleBlock b = judgeDribbleBlock(w, p, j.best_other_unum);
    block_spot_ = b.point;
    return b.self_blocks;
}

std::optional<skills::BodyCommand> PlayerBrain::blockRun(const skills::WorldView& w) const {
    const Vec2 spot = block_spot_;
    skills::GoToOptions opt;
    opt.dist_tolerance_m = 0.5;
    opt.stamina_reserve = config().stamina.chase_reserve;
    if (auto go = skills::goToPoint(w, spot, opt)) return go;
    return skills::turnToPoint(w, w.ball.pos, 0.3);
}

std::optional<skills::BodyCommand> PlayerBrain::contestBall(const skills::WorldView& w) {
    // An opponent plays the ball before we can: knock it away if the tackle is likely to hit.
    const wm::InterceptTable& table = w.intercepts();
    if (table.opponentCycles() > 1 || table.opponentCycles() > table.selfCycles()) return std::nullopt;
    const auto plan = skills::planTackle(w, config().tackle.min_probability, config().tackle.through_opponent);
    if (!plan) return std::nullopt;
    setActivity("tackle");
    return plan->command;
}

std::optional<skills::BodyCommand> PlayerBrain::ballAction(DecisionContext& ctx) {
    const skills::WorldView& w = ctx.view;
    setActivity("kick");
    if (committed_ && w.time - committed_time_ <= 3) {
        if (auto c = execute(*committed_)) return c;
    }
    const bool contested = w.intercepts().opponentCycles() == 0;
    const BallDecision d = contested && w.ball.pos.x() < config().roles.contested_clear_x
                               ? clearDecision(w)
                               : decision_->decide(ctx);
    // kick_pass@7,12.30,-4.50: the choice, its candidate (receiver) and target, team frame.
    setActivity(fmt::format("kick_{}@{},{:.2f},{:.2f}", activityName(d.activity), d.candidate,
                            d.target.x(), d.target.y()));
    auto cmd = execute(d);
    // Only a kick that is really sent starts a possession; a turn or a dash towards the
    // ball, or the hold fallback, leaves the choice open for the next decision.
    const bool kicks = cmd && std::holds_alternative<core::cmd::Kick>(*cmd);
    if (!cmd) cmd = skills::holdBall(w, skills::WorldView::theirGoal());
    if (d.activity == Activity::Pass || d.activity == Activity::Shoot ||
        d.activity == Activity::Clear) {
        committed_ = d;
        committed_time_ = w.time;
    } else {
        committed_.reset();
    }
    if (kicks) decision_->executed(d, ctx);
    if (kicks && d.activity == Activity::Pass && config().roles.pass_call_cycles > 0 && d.candidate > 0) {
        say_ = core::msg::encodePass(d.candidate);
        pass_sent_time_ = w.time;
    }
    return cmd;
}

std::optional<skills::BodyCommand> PlayerBrain::execute(const BallDecision& d) {
    const skills::WorldView& w = view();
    switch (d.activity) {
        case Activity::Pass: {
            auto p = d.end_speed >= 0 ? skills::pass(w, d.target, d.end_speed) : skills::pass(w, d.target);
            if (p) return p->command;
            return std::nullopt;
        }
        case Activity::Shoot: {
            auto p = skills::shoot(w, d.target);
            if (p) return p->command;
            return std::nullopt;
        }
        case Activity::Clear: {
            auto p = skills::clearBall(w);
            if (p) return p->command;
            return std::nullopt;
        }
        case Activity::Dribble:
            return skills::dribble(w, core::angleOf(d.target - w.self.pos));
        case Activity::Hold:
            return skills::holdBall(w, d.target);
    }
    return std::nullopt;
}

std::optional<skills::BodyCommand> PlayerBrain::position(bool ball_ours) {
    const skills::WorldView& w = view();
    PositionTarget t = positionTarget(config().formation, flc_, w, offsideLine(), ball_ours);
    bool opened = false;
    if (ball_ours) {
        const Vec2 open = openPoint(config().formation, config().baseline.options, w, t.point, offsideLine());
        opened = (open - t.point).norm() > 1e-6;
        if (opened) t.point = keepSpacing(config().formation, w, open);
    }
    setActivity(t.covering ? "cover" : opened ? "open" : "position");
    skills::GoToOptions opt;
    opt.dist_tolerance_m = 1.0;
    opt.stamina_reserve = config().stamina.position_reserve;
    // Away from the ball, run at the power the stamina capacity affords for the rest of
    // the game; near it (or near our goal) at full power.
    const StaminaParams& st = config().stamina;
    const bool urgent = (w.ball.pos - w.self.pos).norm() < st.urgent_ball_dist_m ||
                        (w.ball.pos - skills::WorldView::ourGoal()).norm() < st.urgent_ball_dist_m;
    if (!urgent)
        opt.max_power = std::clamp(skills::capacityPower(w, opt.stamina_reserve) * st.capacity_share,
                                   st.min_position_power, 100.0);
    if (auto go = skills::goToPoint(w, t.point, opt)) return go;
    return skills::turnToPoint(w, w.ball.pos, 0.3);
}

}  // namespace fuzzball::agent
