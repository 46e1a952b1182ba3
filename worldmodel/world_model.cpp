// WorldModel: message intake and the per-cycle update; see world_model.hpp.
#include "worldmodel/world_model.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

namespace fuzzball::wm {

namespace {

using core::PlayMode;

// Modes in which nothing moves (the server zeroes velocities).
bool frozenMode(PlayMode m) { return m == PlayMode::BeforeKickOff || m == PlayMode::TimeOver; }

bool kickAllowed(PlayMode m) {
    switch (m) {
        case PlayMode::BeforeKickOff: case PlayMode::AfterGoal_L: case PlayMode::AfterGoal_R:
        case PlayMode::OffSide_L: case PlayMode::OffSide_R: case PlayMode::IllegalDefense_L:
        case PlayMode::IllegalDefense_R: case PlayMode::FoulCharge_L: case PlayMode::FoulCharge_R:
        case PlayMode::FoulPush_L: case PlayMode::FoulPush_R: case PlayMode::BackPass_L:
        case PlayMode::BackPass_R: case PlayMode::FreeKickFault_L: case PlayMode::FreeKickFault_R:
        case PlayMode::CatchFault_L: case PlayMode::CatchFault_R: case PlayMode::TimeOver:
            return false;
        default: return true;
    }
}

double viewHalfAngle(core::msg::ViewWidth w, const core::ServerParams& sp) {
    // Synch see (v18+): narrow 60, normal 120, wide 180 degrees in total (visible_angle
    // x 2/3, 4/3, 2).
    const double va = sp.visible_angle;
    switch (w) {
        case core::msg::ViewWidth::Narrow: return core::deg2rad(va / 3.0);
        case core::msg::ViewWidth::Normal: return core::deg2rad(va * 2.0 / 3.0);
        case core::msg::ViewWidth::Wide: return core::deg2rad(va);
    }
    return core::deg2rad(va * 2.0 / 3.0);
}

}  // namespace

WorldModel::WorldModel() {
    types_.push_back(core::defaultPlayerType(sp_));
    self_.setType(types_[0]);
}

core::Result<bool> WorldModel::onMessage(std::string_view datagram) {
    auto parsed = core::parseServerMessage(datagram);
    if (!parsed) return parsed.error();
    onServerMessage(*parsed);
    return true;
}

void WorldModel::onServerMessage(const core::ServerMessage& m) {
    std::visit(
        [this](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, core::msg::InitReply>) onInit(v);
            else if constexpr (std::is_same_v<T, core::msg::ServerParamMessage>) onServerParam(v.params);
            else if constexpr (std::is_same_v<T, core::msg::PlayerParamMessage>) onPlayerParam(v.params);
            else if constexpr (std::is_same_v<T, core::msg::PlayerTypeMessage>) onPlayerType(v.type);
            else if constexpr (std::is_same_v<T, core::msg::SenseBodyMessage>) onSenseBody(v);
            else if constexpr (std::is_same_v<T, core::msg::SeeMessage>) onSee(v);
            else if constexpr (std::is_same_v<T, core::msg::HearMessage>) onHear(v);
            else if constexpr (std::is_same_v<T, core::msg::FullStateMessage>) onFullState(v);
            else if constexpr (std::is_same_v<T, core::msg::ChangePlayerTypeMessage>) onChangePlayerType(v);
            else if constexpr (std::is_same_v<T, core::msg::ScoreMessage>) onScore(v);
            else if constexpr (std::is_same_v<T, core::msg::OkReply>) onOk(v);
            else if constexpr (std::is_same_v<T, core::msg::ReconnectReply>) {
                side_ = v.side;
                setPlayMode(v.play_mode);
            }
        },
        m);
}

void WorldModel::onInit(const core::msg::InitReply& init) {
    if (init.client != core::msg::InitReply::Client::Player) return;
    side_ = init.side;
    unum_ = init.unum;
    setPlayMode(init.play_mode);
    if (side_) players_.setSelf(*side_, unum_);
}

void WorldModel::onServerParam(const core::ServerParams& sp) {
    sp_ = sp;
    om_.setParams(sp_);
    localizer_.setGoalWidth(sp_.goal_width);
    types_[0] = core::defaultPlayerType(sp_);
    if (self_.state().type_id == 0) self_.setType(types_[0]);
}

void WorldModel::onPlayerParam(const core::PlayerParams& pp) { pp_ = pp; }

void WorldModel::onPlayerType(const core::PlayerType& t) {
    if (t.id < 0 || t.id > 64) return;
    if (static_cast<int>(types_.size()) <= t.id) types_.resize(t.id + 1, types_[0]);
    types_[t.id] = t;
    if (self_.state().type_id == t.id) self_.setType(t);
}

const core::PlayerType& WorldModel::playerType(int id) const {
    if (id < 0 || id >= static_cast<int>(types_.size())) return types_[0];
    return types_[id];
}

void WorldModel::onChangePlayerType(const core::msg::ChangePlayerTypeMessage& m) {
    if (!side_) return;
    if (m.goalie) {
        if (m.side && *m.side == *side_ && m.unum == unum_) self_.setGoalie(true);
        return;
    }
    if (m.type) {  // a teammate (or we)
        if (m.unum == unum_) self_.setType(playerType(*m.type));
        else players_.setType(*side_, m.unum, *m.type);
    } else {
        players_.setType(core::msg::opposite(*side_), m.unum, -1);
    }
}

void WorldModel::onOk(const core::msg::OkReply& ok) {
    if (ok.command == "gaussian_see") om_.setGaussian(true);
}

void WorldModel::onScore(const core::msg::ScoreMessage& score) {
    our_score_ = score.our;
    their_score_ = score.their;
}

void WorldModel::noteCommandsSent(const std::vector<core::PlayerCommand>& commands) {
    commands_.insert(commands_.end(), commands.begin(), commands.end());
    commands_mode_ = play_mode_;
    cycle_closed_ = true;
}

void WorldModel::noteCommandsSent(std::string_view datagram) {
    const std::string_view init = "(init ";
    if (datagram.substr(0, init.size()) == init) {
        const size_t end = datagram.find_first_of(" ()", init.size());
        team_name_ = std::string(datagram.substr(init.size(), end == std::string_view::npos
                                                                  ? std::string_view::npos
                                                                  : end - init.size()));
        return;
    }
    noteCommandsSent(core::parsePlayerCommands(datagram).commands);
}

double WorldModel::toOurFrameAngle(double global_rad) const {
    return attackSign() > 0 ? global_rad : core::normalizeAngle(global_rad + core::kPi);
}

void WorldModel::setPlayMode(PlayMode m) {
    const bool teleports = play_mode_ == PlayMode::BeforeKickOff || play_mode_ == PlayMode::AfterGoal_L ||
                           play_mode_ == PlayMode::AfterGoal_R;
    // Players may have moved anywhere (move command, kick-off placement) while play stood.
    if (teleports && m != play_mode_) players_.markUnseenLost();
    play_mode_ = m;
}

std::vector<core::msg::PlayerSay> WorldModel::opponentsToSay() const {
    const Vec2 from = ball_.state().known ? ball_.state().pos : self().pos;
    std::vector<const PlayerState*> near;
    for (const PlayerState* p : opponents(1))
        if (p->unum > 0 && (p->pos - self().pos).norm() <= kSayPlayersWithinM) near.push_back(p);
    std::sort(near.begin(), near.end(), [&](const PlayerState* a, const PlayerState* b) {
        return (a->pos - from).squaredNorm() < (b->pos - from).squaredNorm();
    });
    std::vector<core::msg::PlayerSay> out;
    for (size_t i = 0; i < near.size() && i < 2; ++i)
        out.push_back({near[i]->unum, near[i]->pos + near[i]->vel});
    return out;
}

// ---- per-step update ---------------------------------------------------------------------

std::optional<WorldModel::KickPush> WorldModel::kickPush(const core::cmd::Kick& k, PlayMode mode) const {
    const SelfState& me = self_.state();
    const core::PlayerType& type = self_.type();
    if (!ball_.state().known || !kickAllowed(mode)) return std::nullopt;
    const Vec2 rel = ball_.state().pos - me.pos;
    const double dist = rel.norm();
    if (dist > type.kickableArea(sp_)) return std::nullopt;
    const double power = std::clamp(k.power, sp_.minpower, sp_.maxpower);
    const double dir_diff = std::abs(core::normalizeAngle(core::angleOf(rel) - me.body_rad));
    const double dist_ball = std::max(0.0, dist - type.player_size - sp_.ball_size);
    const double eff = power * type.kick_power_rate *
                       (1.0 - 0.25 * dir_diff / core::kPi - 0.25 * dist_ball / type.kickable_margin);
    KickPush push;
    push.accel = core::polar(eff, me.body_rad + core::deg2rad(std::clamp(k.dir, sp_.minmoment, sp_.maxmoment)));
    if (push.accel.norm() > sp_.ball_accel_max) push.accel *= sp_.ball_accel_max / push.accel.norm();
    const double pos_rate = 0.5 + 0.25 * (dir_diff / core::kPi + dist_ball / type.kickable_margin);
    const double speed_rate = 0.5 + 0.5 * ball_.state().vel.norm() / (sp_.ball_speed_max * sp_.ball_decay);
    const double max_rand = type.kick_rand * (std::abs(power) / sp_.maxpower) * (pos_rate + speed_rate);
    push.var = max_rand * max_rand / 6.0 + 0.02 * push.accel.squaredNorm();
    return push;
}

std::optional<core::msg::BallSay> WorldModel::ballAfterKick(const core::cmd::Kick& k) const {
    const std::optional<KickPush> push = kickPush(k, play_mode_);
    if (!push) return std::nullopt;
    const BallState& ball = ball_.state();
    Vec2 vel = ball.vel + push->accel;
    if (vel.norm() > sp_.ball_speed_max) vel *= sp_.ball_speed_max / vel.norm();
    core::msg::BallSay b;
    b.pos = ball.pos + vel;
    b.vel = vel * sp_.ball_decay;
    const double vel_var = ball.vel_sigma_m * ball.vel_sigma_m + push->var;
    b.pos_sigma_m = std::sqrt(ball.pos_sigma_m * ball.pos_sigma_m + vel_var);
    b.vel_sigma = std::sqrt(vel_var) * sp_.ball_decay;
    return b;
}

std::optional<core::msg::BallSay> WorldModel::ballToSay(const core::cmd::Kick* kick) const {
    if (kick) {
        if (auto b = ballAfterKick(*kick)) return b;
    }
    const BallState& ball = ball_.state();
    if (!ball.known || ball.seen_age_cycles > 0) return std::nullopt;
    core::msg::BallSay b;
    b.pos = ballPosAfter(1);
    b.vel = ballVelAfter(1);
    const double noise = sp_.ball_rand * ball.vel.norm();  // the step's own noise
    const double vel_var = ball.vel_sigma_m * ball.vel_sigma_m + noise * noise;
    b.pos_sigma_m = std::sqrt(ball.pos_sigma_m * ball.pos_sigma_m + vel_var);
    b.vel_sigma = std::sqrt(vel_var) * sp_.ball_decay;
    return b;
}

void WorldModel::step(bool moving) {
    // Our own kick in the step just simulated: its push on the ball, as the server computes it.
    Vec2 accel = Vec2::Zero();
    double accel_var = 0.0;
    for (const auto& c : commands_) {
        if (const auto* k = std::get_if<core::cmd::Kick>(&c)) {
            if (const std::optional<KickPush> push = kickPush(*k, commands_mode_)) {
                accel += push->accel;
                accel_var += push->var;
            }
        } else if (std::holds_alternative<core::cmd::Tackle>(c)) {
            accel_var += 1.0;  // a tackle may or may not have hit the ball
        }
    }
    if (moving) {
        ball_.predict(sp_, accel, accel_var);
    } else {
        ball_.age();
    }
    players_.predict(moving);
}

void WorldModel::onSenseBody(const core::msg::SenseBodyMessage& sb) {
    const bool new_step = !had_sense_body_ || sb.time > time_ || cycle_closed_;
    had_sense_body_ = true;
    if (sb.time != time_) heard_.clear();
    // Objects move in every mode but the frozen ones; the mode that mattered is the one
    // in force during the step (the one when the commands were sent).
    const bool moving = !frozenMode(cycle_closed_ ? commands_mode_ : play_mode_);
    if (new_step) step(moving);
    self_.onSenseBody(sb, new_step, commands_mode_, commands_, sp_, attackSign());
    view_width_ = sb.view_width;
    view_half_angle_ = viewHalfAngle(sb.view_width, sp_);
    time_ = sb.time;
    if (new_step) {
        commands_.clear();
        cycle_closed_ = false;
        applyHeardBall();
        applyHeardOpponents();
    }
}

ObserverView WorldModel::observer() const {
    const SelfState& me = self_.state();
    ObserverView v;
    v.pos = me.pos;
    v.pos_cov = self_.posCov();
    v.head_rad = me.faceRad();
    v.head_var = self_.bodyVar();
    v.vel = me.vel;
    v.vel_sigma = self_.velSigma();
    const PosePrior prior = self_.prior();
    v.focus_dist_m = prior.focus_dist_m;
    v.focus_dir_rad = prior.focus_dir_rad;
    return v;
}

void WorldModel::onSee(const core::msg::SeeMessage& see) {
    if (see.time > time_) time_ = see.time;
    const bool told = fullstate_time_ == see.time;  // fullstate already told these parts
    if (told && fullstate_parts_.all()) return;
    if (!told || !fullstate_parts_.self) {
        last_pose_ = localizer_.localize(see, om_, self_.prior());
        self_.onPose(last_pose_);
    }
    if (!self_.state().localized) return;
    const ObserverView view = observer();
    if (!told || !fullstate_parts_.ball) observeBall(see, view);
    if (!told || !fullstate_parts_.players) observePlayers(see, view);
}

void WorldModel::observeBall(const core::msg::SeeMessage& see, const ObserverView& view) {
    if (see.ball && see.ball->dist_m) {
        const auto& b = *see.ball;
        ball_.update(observeMovable(view, om_, *b.dist_m, b.dir_deg, b.dist_chg_m, b.dir_chg_deg));
        return;
    }
    const BallState& bs = ball_.state();
    if (!bs.known) return;
    // Not reported although it should be in view: it is not where we think.
    const Vec2 rel = bs.pos - view.pos;
    const double dist = rel.norm();
    const double ang = std::abs(core::normalizeAngle(core::angleOf(rel) - view.head_rad));
    const double margin = std::atan2(2.0 * bs.pos_sigma_m, std::max(dist, 0.1)) + core::deg2rad(2.0);
    if (ang + margin < view_half_angle_ || dist + 2.0 * bs.pos_sigma_m < sp_.visible_distance - 0.3) {
        ball_.markMissing();
    }
}

std::optional<Side> WorldModel::sideOfTeam(std::string_view team) const {
    if (team.empty() || team_name_.empty() || !side_) return std::nullopt;
    if (team == team_name_) return side_;
    return core::msg::opposite(*side_);
}

void WorldModel::observePlayers(const core::msg::SeeMessage& see, const ObserverView& view) {
    std::vector<PlayerObservation> seen;
    seen.reserve(see.players.size());
    for (const auto& p : see.players) {
        if (!p.dist_m) continue;
        PlayerObservation o;
        o.side = sideOfTeam(p.team);
        o.unum = p.unum;
        o.goalie = p.goalie;
        o.obs = observeMovable(view, om_, *p.dist_m, p.dir_deg, p.dist_chg_m, p.dir_chg_deg);
        if (p.body_dir_deg) o.body_rad = core::normalizeAngle(view.head_rad + core::deg2rad(*p.body_dir_deg));
        if (p.head_dir_deg) o.face_rad = core::normalizeAngle(view.head_rad + core::deg2rad(*p.head_dir_deg));
        o.tackling = p.tackling;
        o.kicking = p.kicking;
        seen.push_back(std::move(o));
    }
    ViewCone cone{view.pos, view.head_rad, view_half_angle_, sp_.visible_distance};
    players_.update(seen, cone);
}

void WorldModel::onHear(const core::msg::HearMessage& hear) {
    using core::msg::HearSender;
    using core::msg::RefereeEvent;
    if (hear.sender == HearSender::Referee && hear.referee) {
        const auto& r = *hear.referee;
        if (r.event == RefereeEvent::PlayMode && r.play_mode) {
            setPlayMode(*r.play_mode);
        } else if (r.event == RefereeEvent::Goal && r.side) {
            const bool ours = side_ && *r.side == *side_;
            (ours ? our_score_ : their_score_) = r.number;
            setPlayMode(*r.side == Side::Left ? PlayMode::AfterGoal_L : PlayMode::AfterGoal_R);
        } else if (r.event == RefereeEvent::GoalieCatchBall && r.side) {
            setPlayMode(*r.side == Side::Left ? PlayMode::FreeKick_L : PlayMode::FreeKick_R);
        }
        return;
    }
    if (hear.sender == HearSender::Self) return;
    HeardMessage h;
    h.time = hear.time;
    h.sender = hear.sender;
    h.unum = hear.unum;
    if (hear.dir_deg) h.dir_rad = core::deg2rad(*hear.dir_deg);
    h.text = hear.message;
    if (h.sender == HearSender::Teammate) {
        std::optional<core::msg::BallSay> ball = core::msg::decodeBallSay(h.text);
        if (!ball) ball = core::msg::decodeClaimBall(h.text);
        if (ball) {
            heard_ball_ = HeardBall{hear.time, *ball};
            applyHeardBall();  // now, or after the step to its time
        }
        std::vector<core::msg::PlayerSay> opponents = core::msg::decodeClaimOpponents(h.text);
        if (!opponents.empty()) {
            heard_opponents_ = HeardOpponents{hear.time, std::move(opponents)};
            applyHeardOpponents();
        }
    }
    heard_.push_back(std::move(h));
}

void WorldModel::onFullState(const core::msg::FullStateMessage& fs) {
    fullstate_time_ = fs.time;
    time_ = fs.time;
    setPlayMode(fs.play_mode);
    our_score_ = fs.score_our;
    their_score_ = fs.score_their;
    if (fullstate_parts_.ball)
        ball_.setExact(Vec2(fs.ball.x_m, fs.ball.y_m), Vec2(fs.ball.vx_m_per_cycle, fs.ball.vy_m_per_cycle));
    if (fullstate_parts_.players) players_.removeUnnamed();
    for (const auto& p : fs.players) {
        const Vec2 pos(p.x_m, p.y_m), vel(p.vx_m_per_cycle, p.vy_m_per_cycle);
        const double body = core::deg2rad(p.body_deg), neck = core::deg2rad(p.neck_deg);
        if (side_ && p.side == *side_ && p.unum == unum_) {
            if (fullstate_parts_.self) self_.setExact(pos, vel, body, neck);
            self_.setStamina(p.stamina, p.effort, p.recovery, p.capacity.value_or(self_.state().capacity));
            self_.setGoalie(p.goalie);
            if (p.type != self_.state().type_id) self_.setType(playerType(p.type));
            continue;
        }
        if (fullstate_parts_.players)
            players_.setExact(p.side, p.unum, p.goalie, p.type, pos, vel, body,
                              core::normalizeAngle(body + neck));
        else if (fullstate_parts_.types)
            players_.setType(p.side, p.unum, p.type);
    }
}

// A teammate's kick as he said it: the ball's state for the cycle he named, as good as a
// near look (his kick noise aside), so it replaces an estimate that missed the kick.
void WorldModel::applyHeardBall() {
    if (!heard_ball_ || heard_ball_->time > time_) return;  // for a step still to come
    if (heard_ball_->time < time_) {
        heard_ball_.reset();
        return;
    }
    const core::msg::BallSay& heard = heard_ball_->ball;
    MovableObservation obs;
    obs.pos = heard.pos;
    obs.vel = heard.vel;
    obs.has_vel = true;
    obs.pos_cov = Eigen::Matrix2d::Identity() * heard.pos_sigma_m * heard.pos_sigma_m;
    obs.vel_cov = Eigen::Matrix2d::Identity() * heard.vel_sigma * heard.vel_sigma;
    // A ball we saw last cycle that the message cannot explain is ours to keep: the speaker
    // may not have seen the kick we saw.
    if (ball_.state().known && ball_.state().seen_age_cycles <= 1) {
        ball_.fuse(obs);
    } else {
        ball_.update(obs, false);
    }
    heard_ball_.reset();
}

void WorldModel::applyHeardOpponents() {
    if (!heard_opponents_ || heard_opponents_->time > time_) return;
    if (heard_opponents_->time == time_ && side_) {
        for (const auto& p : heard_opponents_->players)
            players_.hear(core::msg::opposite(*side_), p.unum, p.pos, kHeardPlayerSigmaM);
    }
    heard_opponents_.reset();
}

bool WorldModel::ballKickable() const {
    if (!ball_.state().known) return false;
    return (ball_.state().pos - self().pos).norm() <= self_.type().kickableArea(sp_);
}

const PlayerState* WorldModel::teammate(int unum) const {
    return side_ ? players_.find(*side_, unum) : nullptr;
}

const PlayerState* WorldModel::opponent(int unum) const {
    if (!side_) return nullptr;
    return players_.find(core::msg::opposite(*side_), unum);
}

std::vector<const PlayerState*> WorldModel::teammates(int max_age) const {
    std::vector<const PlayerState*> out;
    for (const auto& p : players_.players())
        if (side_ && p.side && *p.side == *side_ && p.age_cycles <= max_age &&
            p.pos_sigma_m < PlayerTracker::kMaxSigma)
            out.push_back(&p);
    return out;
}

std::vector<const PlayerState*> WorldModel::opponents(int max_age) const {
    std::vector<const PlayerState*> out;
    for (const auto& p : players_.players())
        if (side_ && p.side && *p.side != *side_ && p.age_cycles <= max_age &&
            p.pos_sigma_m < PlayerTracker::kMaxSigma)
            out.push_back(&p);
    return out;
}

}  // namespace fuzzball::wm
