// See agent_base.hpp.
#include "agent/agent_base.hpp"

#include <filesystem>

#include "agent/log.hpp"
#include "core/messages/team_say.hpp"
#include "skills/neck_view.hpp"

namespace fuzzball::agent {

namespace msg = core::msg;

AgentBase::AgentBase(const AgentSetup& setup, const msg::InitReply& init)
    : setup_(setup), side_(init.side.value_or(msg::Side::Left)), unum_(init.unum) {
    wm_.setTeamName(setup.team);
    wm_.setFullstateParts(setup.config.fullstate);
    wm_.onInit(init);
    events_.mode = last_mode_ = init.play_mode;
    if (!setup.log_dir.empty()) openTraces(setup);
}

// TEAM_NN.trace: one line a cycle of what the player did and believed of itself and the
// ball; TEAM_NN.players: the players it believed in, for comparing with the rcg.
void AgentBase::openTraces(const AgentSetup& setup) {
    std::error_code ec;
    std::filesystem::create_directories(setup.log_dir, ec);
    const std::string stem =
        setup.log_dir + "/" + setup.team + "_" + (unum_ < 10 ? "0" : "") + std::to_string(unum_);
    trace_.open(stem + ".trace");
    players_trace_.open(stem + ".players");
    if (!trace_ || !players_trace_) {
        logger("agent")->warn("cannot write the trace files {}.trace / .players", stem);
        return;
    }
    trace_ << "# time mode activity ball_owner self_x self_y ball_x ball_y self_body_deg "
              "self_vx self_vy ball_vx ball_vy ball_age pose_age\n";
    players_trace_ << "# time, then per player: t|o unum x y age_cycles (teammates, opponents)\n";
}

AgentBase::~AgentBase() = default;

void AgentBase::onMessage(const core::ServerMessage& m) {
    if (const auto* h = std::get_if<msg::HearMessage>(&m)) {
        if (h->referee) pending_referee_.push_back(*h->referee);
    }
    if (const auto* init = std::get_if<msg::InitReply>(&m)) {
        (void)init;  // already applied in the constructor
        return;
    }
    wm_.onServerMessage(m);
}

void AgentBase::commandsSent(const std::vector<core::PlayerCommand>& sent) {
    for (const auto& c : sent) {
        if (std::holds_alternative<core::cmd::Kick>(c)) events_.last_kick_time = wm_.time();
        if (std::holds_alternative<core::cmd::Catch>(c))
            catch_ban_until_ = wm_.time() + wm_.serverParams().catch_ban_cycle;
    }
    wm_.noteCommandsSent(sent);
}

std::optional<double> AgentBase::offsideLine() const {
    if (!wm_.ball().known) return std::nullopt;
    return wm_.toOurFrame(Vec2(wm_.offsideLineX(), 0.0)).x();
}

void AgentBase::buildView() {
    skills::WorldView& v = view_;
    v.sp = &wm_.serverParams();
    v.self_type = &wm_.selfType();
    v.time = wm_.time();
    v.mode = wm_.playMode();
    v.side = side_;
    v.unum = unum_;
    v.goalie = wm_.self().goalie;
    v.self = wm_.self();
    v.self.pos = wm_.toOurFrame(v.self.pos);
    v.self.vel = wm_.toOurFrame(v.self.vel);
    v.self.body_rad = wm_.toOurFrameAngle(v.self.body_rad);
    v.ball = wm_.ball();
    v.ball.pos = wm_.toOurFrame(v.ball.pos);
    v.ball.vel = wm_.toOurFrame(v.ball.vel);
    v.teammates.clear();
    v.opponents.clear();
    for (const wm::PlayerState& p : wm_.players()) {
        if (!p.side || p.age_cycles > 60) continue;
        wm::PlayerState q = p;
        q.pos = wm_.toOurFrame(p.pos);
        q.vel = wm_.toOurFrame(p.vel);
        if (p.body_rad) q.body_rad = wm_.toOurFrameAngle(*p.body_rad);
        if (p.face_rad) q.face_rad = wm_.toOurFrameAngle(*p.face_rad);
        (*p.side == side_ ? v.teammates : v.opponents).push_back(q);
    }
    v.catch_ban_cycles = std::max(0, catch_ban_until_ - wm_.time());
    v.player_types = &wm_.playerTypes();
    v.unknown_type = config().opponents.fastest_unknown_type ? core::fastestType(wm_.playerTypes(), wm_.serverParams())
                                                             : nullptr;
    v.opponent_reach_per_age_m = config().opponents.reach_per_age_m;
    v.intercept_cache.reset();
    v.offside_x = offsideLine();
}

void AgentBase::updateEvents() {
    GameEvents& e = events_;
    e.time = wm_.time();
    e.previous_mode = last_mode_;
    e.mode = wm_.playMode();
    e.mode_changed = e.mode != last_mode_;
    if (e.mode_changed) mode_since_ = e.time;
    last_mode_ = e.mode;
    e.cycles_in_mode = e.time - mode_since_;
    e.referee = std::move(pending_referee_);
    pending_referee_.clear();
    e.our_score = wm_.ourScore();
    e.their_score = wm_.theirScore();
    e.goal_for = e.our_score > last_our_score_;
    e.goal_against = e.their_score > last_their_score_;
    last_our_score_ = e.our_score;
    last_their_score_ = e.their_score;
    const wm::BallControl bc = wm_.ballControl();
    BallOwner owner = BallOwner::Unknown;
    int owner_unum = 0;
    if (bc.kickable) {
        switch (bc.who) {
            case wm::BallControl::Who::Self: owner = BallOwner::Self; break;
            case wm::BallControl::Who::Teammate: owner = BallOwner::Teammate; break;
            case wm::BallControl::Who::Opponent: owner = BallOwner::Opponent; break;
            default: break;
        }
        if (bc.player) owner_unum = bc.player->unum;
    }
    if (owner != BallOwner::Unknown && (owner != e.owner || owner_unum != e.owner_unum)) {
        e.owner = owner;
        e.owner_unum = owner_unum;
        e.owner_since = e.time;
    }
}

void AgentBase::decide(ActionEffector& out) {
    buildView();
    updateEvents();
    activity_ = "idle";
    act(out);
    if (config().ball_in_claims || config().opponents_in_claims) wordsInClaim(out);
    if (config().announce_kicks) announceKick(out);
    if (config().focus_on_ball) focusOnBall(out);
    writeTrace();
}

// The focus point follows the ball, so each see measures the ball and the players around it
// with half the distance noise. A view change this cycle moves the bound on the focus
// direction: the focus then waits a cycle.
void AgentBase::focusOnBall(ActionEffector& out) const {
    const skills::WorldView& w = view_;
    if (!w.ball.known || out.hasView()) return;
    const double body_after = skills::bodyAfter(w, out.body());
    const double neck_after = out.neck() ? skills::neckAfter(w, *out.neck()) : w.self.neck_rad;
    if (const auto focus = skills::focusOn(w, body_after, neck_after, wm_.viewHalfAngleRad(),
                                           w.ball.pos + w.ball.vel))
        out.add(*focus);
}

// A teammate's eyes tell him of a kick a see or two late (a see every second cycle, the
// velocity only from the ball's change between sees); the kicker knows it as he kicks.
void AgentBase::announceKick(ActionEffector& out) const {
    if (!out.body()) return;
    const auto* kick = std::get_if<core::cmd::Kick>(&*out.body());
    if (!kick) return;
    if (const auto ball = wm_.ballAfterKick(*kick)) out.say(core::msg::encodeBallSay(*ball));
}

// A claim is said every cycle by whoever goes for the ball, nearly always looking at it: the
// ball it carries reaches the teammates who look elsewhere (one message a cycle gets through).
// Between his sees the ball he knows is no news; the opponents around it he saw may be.
void AgentBase::wordsInClaim(ActionEffector& out) const {
    const std::optional<std::string> said = out.said();
    if (!said) return;
    const std::optional<int> cycles = core::msg::decodeClaim(*said);
    if (!cycles) return;
    const auto* kick = out.body() ? std::get_if<core::cmd::Kick>(&*out.body()) : nullptr;
    if (config().ball_in_claims) {
        if (const auto ball = wm_.ballToSay(kick)) {
            out.say(core::msg::encodeClaimWithBall(*cycles, *ball));
            return;
        }
    }
    if (config().opponents_in_claims) {
        const std::vector<core::msg::PlayerSay> opponents = wm_.opponentsToSay();
        if (!opponents.empty()) out.say(core::msg::encodeClaimWithOpponents(*cycles, opponents));
    }
}

void AgentBase::writeTrace() {
    if (!trace_) return;
    const char* owner = "-";
    switch (events_.owner) {
        case BallOwner::Self: owner = "self"; break;
        case BallOwner::Teammate: owner = "mate"; break;
        case BallOwner::Opponent: owner = "opp"; break;
        default: break;
    }
    trace_ << view_.time << ' ' << core::playModeName(events_.mode) << ' ' << activity_ << ' '
           << owner << ' ' << view_.self.pos.x() << ' ' << view_.self.pos.y() << ' '
           << view_.ball.pos.x() << ' ' << view_.ball.pos.y() << ' '
           << core::rad2deg(view_.self.body_rad) << ' ' << view_.self.vel.x() << ' '
           << view_.self.vel.y() << ' ' << view_.ball.vel.x() << ' ' << view_.ball.vel.y() << ' '
           << view_.ball.pos_age_cycles << ' ' << view_.self.pose_age_cycles << '\n';
    if (!players_trace_) return;
    players_trace_ << view_.time;
    auto write = [&](const char* kind, const wm::PlayerState& p) {
        players_trace_ << ' ' << kind << ' ' << p.unum << ' ' << p.pos.x() << ' ' << p.pos.y()
                       << ' ' << p.age_cycles;
    };
    for (const auto& p : view_.teammates) write("t", p);
    for (const auto& p : view_.opponents) write("o", p);
    players_trace_ << '\n';
}

void AgentBase::shutdown(ShutdownReason reason) {
    if (shut_down_) return;
    shut_down_ = true;
    onShutdown(reason);
    if (trace_) trace_.flush();
    logger("agent")->debug("{} {}: shutdown ({})", setup_.team, unum_, shutdownReasonName(reason));
}

}  // namespace fuzzball::agent
