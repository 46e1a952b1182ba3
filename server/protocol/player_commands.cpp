// Execution of player commands with the per-cycle rules of reference 3.2 and the replies of
// section 9 (silently ignored cases included). Which commands may share a cycle is decided by
// core::CommandSlots (the same rule the physics replay uses); each command has its handler.
#include <algorithm>
#include <cmath>

#include "core/commands/command_slots.hpp"
#include "core/field.hpp"
#include "server/log/rcg_writer.hpp"
#include "server/physics/physics.hpp"
#include "server/referee/penalty_rule.hpp"
#include "server/sensors/body_sensor.hpp"
#include "server/sensors/visual_sensor.hpp"
#include "server/simulation.hpp"

namespace fuzzball::server {

using core::PlayMode;
using core::SlotCommand;
namespace cmd = core::cmd;

namespace {

bool moveAllowed(PlayMode m) {
    return m == PlayMode::BeforeKickOff || m == PlayMode::AfterGoal_L || m == PlayMode::AfterGoal_R;
}

// A team named in attentionto / ear: "our", "opp", "l"/"left", "r"/"right" or a team name;
// Neutral when there is no such team.
Side teamSide(const World& w, const Player& p, const std::string& t) {
    if (t == "our") return p.side;
    if (t == "opp") return opposite(p.side);
    if (t == "l" || t == "left") return Side::Left;
    if (t == "r" || t == "right") return Side::Right;
    return w.sideOfTeam(t);
}

}  // namespace

// One handler per command (std::visit over core::PlayerCommand).
class PlayerCommandExecutor {
public:
    PlayerCommandExecutor(Simulation& sim, ClientId id, Player& p)
        : sim_(sim), w_(sim.world_), sp_(sim.world_.sp), id_(id), p_(p),
          index_(World::index(p.side, p.unum)) {}

    void operator()(const cmd::Dash& v) {
        if (!p_.slots.tryTake(SlotCommand::Dash)) return;
        ++p_.count.dash;
        physics::setDash(p_.body, sp_, v.power, v.dir.value_or(0.0));
    }

    void operator()(const cmd::LegDash& v) {
        // Each leg checks only its own slot; the dash is counted once per cycle.
        const bool was_dashing = p_.slots.legBusy(true) || p_.slots.legBusy(false);
        bool dashed = false;
        if (v.left && p_.slots.tryTake(SlotCommand::LeftLegDash)) {
            physics::setLegDash(p_.body.left_leg, sp_, v.left->power, v.left->dir);
            dashed = true;
        }
        if (v.right && p_.slots.tryTake(SlotCommand::RightLegDash)) {
            physics::setLegDash(p_.body.right_leg, sp_, v.right->power, v.right->dir);
            dashed = true;
        }
        if (dashed && !was_dashing) ++p_.count.dash;
    }

    void operator()(const cmd::Turn& v) {
        if (!p_.slots.tryTake(SlotCommand::Turn)) return;
        ++p_.count.turn;
        physics::Rng rng = w_.noise(Noise::Turn, index_);
        physics::turn(p_.body, sp_, v.moment, rng);
    }

    void operator()(const cmd::TurnNeck& v) {
        if (!p_.slots.tryTake(SlotCommand::TurnNeck)) return;
        ++p_.count.turn_neck;
        physics::turnNeck(p_.body, sp_, v.moment);
    }

    void operator()(const cmd::Kick& v);
    void operator()(const cmd::LongKick&) { p_.slots.tryTake(SlotCommand::LongKick); }  // no effect in 19
    void operator()(const cmd::Catch& v);
    void operator()(const cmd::Move& v);
    void operator()(const cmd::Tackle& v);
    void operator()(const cmd::Say& v);
    void operator()(const cmd::ChangeView& v);
    void operator()(const cmd::ChangeFocus& v);
    void operator()(const cmd::PointTo& v);
    void operator()(const cmd::AttentionTo& v);
    void operator()(const cmd::Ear& v);
    void operator()(const cmd::Bye&);

    void operator()(const cmd::SenseBody&) { send(senseBodyMessage(w_, p_)); }
    void operator()(const cmd::Score&) {
        send("(score " + std::to_string(w_.time) + " " + std::to_string(w_.team(p_.side).score) + " " +
             std::to_string(w_.team(opposite(p_.side)).score) + ")");
    }
    void operator()(const cmd::Done&) { sim_.clients_[id_].done = true; }
    void operator()(const cmd::SynchSee&) {
        p_.synch_see = true;  // the see counter runs on, now once a cycle
        p_.view_high = true;
        send("(ok synch_see)");
    }
    void operator()(const cmd::GaussianSee&) {
        p_.gaussian_see = true;
        send("(ok gaussian_see)");
    }
    void operator()(const cmd::Compression& v) {
        send(v.level == 0 ? "(ok compression 0)" : "(warning compression_unsupported)");
    }
    void operator()(const cmd::Clang& v) {
        p_.clang_min = v.min;
        p_.clang_max = v.max;
        sim_.playerClangChanged(p_);
        send("(ok clang (ver " + std::to_string(v.min) + " " + std::to_string(v.max) + "))");
    }

private:
    void send(std::string_view msg) { sim_.send(id_, msg); }
    bool goalieMoveWithBall(const cmd::Move& v);

    Simulation& sim_;
    World& w_;
    const core::ServerParams& sp_;
    const ClientId id_;
    Player& p_;
    const int index_;
};

void PlayerCommandExecutor::operator()(const cmd::Kick& v) {
    if (!p_.slots.tryTake(SlotCommand::Kick)) return;
    // Only kicks that reach the ball are counted (kick_power trial 6).
    if (kickForbidden(w_.mode)) {
        p_.state |= kKickFault;
        return;
    }
    // Anybody who reaches a held ball may kick it, which frees it (goalie_holding).
    const int holder = w_.ball_holder;
    w_.ball_holder = -1;
    physics::Rng rng = w_.noise(Noise::Kick, index_);
    core::Vec2 accel;
    if (physics::kick(p_.body, w_.ball, sp_, v.power, v.dir, rng, &accel) == physics::KickOutcome::Kicked) {
        p_.state |= kKick;
        ++p_.count.kick;
        sim_.referee_.ballKicked(sim_, p_, accel.norm());
        return;
    }
    p_.state |= kKickFault;
    w_.ball_holder = holder;
    sim_.referee_.kickAttempted(sim_, p_);
}

void PlayerCommandExecutor::operator()(const cmd::Catch& v) {
    if (!p_.slots.tryTake(SlotCommand::Catch)) return;
    const bool may_catch = w_.mode == PlayMode::PlayOn || isPenaltyMode(w_.mode);
    if (!p_.goalie || !may_catch || p_.catch_ban > 0 || w_.ball_holder >= 0) {
        p_.state |= kCatchFault;
        return;
    }
    p_.catch_ban = sp_.catch_ban_cycle;
    physics::Rng rng = w_.noise(Noise::Catch, index_);
    const auto outcome = physics::goalieCatch(p_.body, w_.ball, sp_, v.dir, rng);
    // A catch is counted when the ball was in reach: caught or punched (goalie_catch,
    // last_touch).
    if (outcome != physics::CatchOutcome::OutOfReach) ++p_.count.catch_;
    if (outcome != physics::CatchOutcome::Caught) {
        p_.state |= kCatchFault;
        if (outcome == physics::CatchOutcome::Missed) sim_.referee_.ballPunched(sim_, p_);
        return;
    }
    p_.state |= kCatch;
    // rcssserver resolves collisions at once after the goalie's jump, the goalie still one of
    // them: landing just touching the ball, he reports (collision (ball)) (goalie_catch).
    sim_.resolveAllCollisions(nullptr, index_, 1);
    w_.ball_holder = index_;
    p_.goalie_moves = 0;
    sim_.referee_.ballCaught(sim_, p_);
}

// The goalie holding the ball in its free kick moves with it (at most goalie_max_moves times;
// a refused move still takes the body slot and counts). false: not that case.
bool PlayerCommandExecutor::goalieMoveWithBall(const cmd::Move& v) {
    const bool holding = w_.ball_holder == index_ &&
                         (w_.mode == PlayMode::FreeKick_L || w_.mode == PlayMode::FreeKick_R);
    if (!holding) return false;
    if (!p_.slots.tryTake(SlotCommand::Move)) return true;
    ++p_.count.move;
    if (sp_.goalie_max_moves >= 0 && p_.goalie_moves >= sp_.goalie_max_moves) {
        send("(error too_many_moves)");
        return true;
    }
    ++p_.goalie_moves;
    // Only the position: a goalie who dashed before keeps his speed (goalie_holding).
    p_.body.pos = core::Vec2(v.x * sign(p_.side), v.y * sign(p_.side));
    physics::placeHeldBall(p_.body, w_.ball, sp_);
    w_.ball.vel = core::Vec2::Zero();
    return true;
}

void PlayerCommandExecutor::operator()(const cmd::Move& v) {
    if (goalieMoveWithBall(v)) return;
    if (!moveAllowed(w_.mode) || !p_.slots.tryTake(SlotCommand::Move)) return;
    ++p_.count.move;
    if (w_.mode == PlayMode::BeforeKickOff && sp_.forbid_kick_off_offside &&
        v.x >= -p_.body.type->player_size)
        send("(warning moving_to_opponent_field)");
    p_.body.pos = core::Vec2(v.x * sign(p_.side), v.y * sign(p_.side));
    p_.body.vel = core::Vec2::Zero();
    sim_.resolveAllCollisions(sim_.ballHolder(), index_);
}

void PlayerCommandExecutor::operator()(const cmd::Tackle& v) {
    if (!p_.slots.tryTake(SlotCommand::Tackle)) return;
    ++p_.count.tackle;
    p_.tackle_cycles = sp_.tackle_cycles;
    bool opponent_has_ball = false;
    for (const Player& o : w_.players) {
        if (o.enabled && o.side != p_.side &&
            (w_.ball.pos - o.body.pos).norm() <= o.body.type->kickableArea(sp_))
            opponent_has_ball = true;
    }
    const bool foul = v.foul.value_or(false) && opponent_has_ball;
    const bool playable = !kickForbidden(w_.mode) || w_.mode == PlayMode::CatchFault_L ||
                          w_.mode == PlayMode::CatchFault_R;
    physics::Rng rng = w_.noise(Noise::Tackle, index_);
    const auto r = physics::tackle(p_.body, w_.ball, sp_, v.power_or_dir, foul, playable, rng);
    if (r.success) {
        p_.state |= kTackle;
        if (playable) {
            w_.ball_holder = -1;
            sim_.referee_.ballKicked(sim_, p_, r.accel.norm());
        }
    } else {
        p_.state |= kTackleFault;
        if (playable) sim_.referee_.kickAttempted(sim_, p_);
    }
    if (!r.success || !playable) return;
    // A successful intentional foul does not freeze the tackler (reference 3.3); only such a
    // tackle is judged for fouls (rcssserver's tackleTaken).
    if (foul) p_.tackle_cycles = 0;
    sim_.referee_.tackleTaken(sim_, p_, foul);
}

void PlayerCommandExecutor::operator()(const cmd::Say& v) {
    if (static_cast<int>(v.message.size()) > sp_.say_msg_size) return;
    ++p_.count.say;
    sim_.audio_.playerSaid(index_, v.message);
    if (sim_.rcg_ && w_.mode != PlayMode::BeforeKickOff && w_.mode != PlayMode::TimeOver)
        sim_.rcg_->message(w_, 1, "((player " + w_.team(p_.side).name + " " +
                                      std::to_string(p_.unum) + ") " + v.message + ")");
    // the trainer with ear on and every online coach hear it at once
    for (const auto& [cid, ci] : sim_.clients_)
        if ((ci.kind == ClientKind::Trainer && ci.ear) || ci.kind == ClientKind::OnlineCoach)
            sim_.send(cid, Audio::playerToTrainer(w_.time, w_, p_, v.message));
}

void PlayerCommandExecutor::operator()(const cmd::ChangeView& v) {
    // In synch-see mode (v18+ clients, or on request) low quality is refused silently.
    const bool low = v.quality && *v.quality == cmd::ViewQuality::Low;
    if (low && p_.synch_see) return;
    p_.view_width = v.width;
    p_.view_high = !low;
    ++p_.count.change_view;
    if (!v.quality) {
        const double half = viewAngle(w_, p_) / 2.0;
        p_.focus_dir = std::clamp(p_.focus_dir, -half, half);
    }
}

void PlayerCommandExecutor::operator()(const cmd::ChangeFocus& v) {
    const double half = viewAngle(w_, p_) / 2.0;
    p_.focus_dist = std::clamp(p_.focus_dist + v.dist, 0.0, 40.0);
    p_.focus_dir = std::clamp(core::normalizeAngle(p_.focus_dir + core::deg2rad(v.dir)), -half, half);
    ++p_.count.change_focus;
}

void PlayerCommandExecutor::operator()(const cmd::PointTo& v) {
    // rcssserver 19 keeps the current point until it expires (turn_neck_view).
    if (v.off || p_.arm_movable > 0) return;
    p_.arm_pointing = true;
    p_.arm_target = p_.body.pos + core::polar(v.dist, p_.body.body + p_.body.neck + core::deg2rad(v.dir));
    p_.arm_movable = sp_.point_to_ban;
    p_.arm_expires = sp_.point_to_duration;
    ++p_.count.pointto;
}

void PlayerCommandExecutor::operator()(const cmd::AttentionTo& v) {
    if (v.off) {
        p_.attention_side = Side::Neutral;
        p_.attention_unum = 0;
        ++p_.count.attentionto;
        return;
    }
    const Side side = teamSide(w_, p_, v.team);
    if (side == Side::Neutral || v.unum < 1 || v.unum > 11) {
        send("(error illegal_command_form)");
        return;
    }
    const Player& target = w_.player(side, v.unum);
    if (&target == &p_ || !target.enabled) return;
    p_.attention_side = side;
    p_.attention_unum = v.unum;
    ++p_.count.attentionto;
}

void PlayerCommandExecutor::operator()(const cmd::Ear& v) {
    bool our = true, opp = true;
    if (!v.team.empty()) {
        const Side side = teamSide(w_, p_, v.team);
        if (side == Side::Neutral) {
            send("(error no team with name " + v.team + ")");
            return;
        }
        our = side == p_.side;
        opp = !our;
    }
    const bool complete = !v.partial || !*v.partial;
    const bool partial = !v.partial || *v.partial;
    if (our) {
        if (complete) p_.ear_our_complete = v.on;
        if (partial) p_.ear_our_partial = v.on;
    }
    if (opp) {
        if (complete) p_.ear_opp_complete = v.on;
        if (partial) p_.ear_opp_partial = v.on;
    }
}

void PlayerCommandExecutor::operator()(const cmd::Bye&) {
    p_.enabled = false;
    p_.client = kNoClient;
    p_.body.pos = parkingSpot(p_.side, p_.unum);
    p_.body.vel = p_.body.accel = core::Vec2::Zero();
    if (w_.ball_holder == index_) w_.ball_holder = -1;
    sim_.clients_.erase(id_);
}

void Simulation::executePlayer(ClientId id, Player& p, const ClientInfo&,
                               const core::PlayerCommand& c) {
    std::visit(PlayerCommandExecutor(*this, id, p), c);
}

}  // namespace fuzzball::server
