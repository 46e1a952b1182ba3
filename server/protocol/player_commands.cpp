// Execution of player commands with the per-cycle rules of reference 3.2 and the replies of
// section 9 (silently ignored cases included).
#include <algorithm>
#include <cmath>

#include "core/field.hpp"
#include "server/physics/physics.hpp"
#include "server/log/rcg_writer.hpp"
#include "server/referee/penalty_rule.hpp"
#include "server/sensors/body_sensor.hpp"
#include "server/sensors/visual_sensor.hpp"
#include "server/simulation.hpp"

namespace fuzzball::server {

using core::PlayMode;
namespace cmd = core::cmd;

namespace {

bool bodyBlocked(const Player& p) { return p.body_slot_used || p.tackle_cycles > 0 || p.foul_cycles > 0; }

bool moveAllowed(PlayMode m) {
    return m == PlayMode::BeforeKickOff || m == PlayMode::AfterGoal_L || m == PlayMode::AfterGoal_R;
}

}  // namespace

void Simulation::executePlayer(ClientId id, Player& p, const ClientInfo& info,
                               const core::PlayerCommand& c) {
    World& w = world_;
    const core::ServerParams& sp = w.sp;
    const int index = World::index(p.side, p.unum);
    (void)info;
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, cmd::Dash>) {
                if (bodyBlocked(p) || p.legs_used) return;
                p.body_slot_used = p.legs_used = true;
                ++p.count.dash;
                physics::setDash(p.body, sp, v.power, v.dir.value_or(0.0));
            } else if constexpr (std::is_same_v<T, cmd::LegDash>) {
                // The leg form checks only the leg slots (reference 3.2 leg quirk).
                if (p.legs_used || p.tackle_cycles > 0 || p.foul_cycles > 0) return;
                p.legs_used = true;
                ++p.count.dash;
                if (v.left) physics::setLegDash(p.body.left_leg, sp, v.left->power, v.left->dir);
                if (v.right) physics::setLegDash(p.body.right_leg, sp, v.right->power, v.right->dir);
            } else if constexpr (std::is_same_v<T, cmd::Turn>) {
                if (bodyBlocked(p)) return;
                p.body_slot_used = true;
                ++p.count.turn;
                physics::turn(p.body, sp, v.moment, w.rng);
            } else if constexpr (std::is_same_v<T, cmd::TurnNeck>) {
                if (p.neck_slot_used) return;
                p.neck_slot_used = true;
                ++p.count.turn_neck;
                physics::turnNeck(p.body, sp, v.moment);
            } else if constexpr (std::is_same_v<T, cmd::Kick>) {
                if (bodyBlocked(p)) return;
                p.body_slot_used = true;
                // Only kicks that reach the ball are counted (kick_power trial 6).
                if (kickForbidden(w.mode)) {
                    p.state |= kKickFault;
                    return;
                }
                const bool held_by_me = w.ball_holder == index;
                if (w.ball_holder >= 0 && !held_by_me) {
                    p.state |= kKickFault;
                    return;
                }
                if (held_by_me) w.ball_holder = -1;
                if (physics::kick(p.body, w.ball, sp, v.power, v.dir, w.rng) ==
                    physics::KickOutcome::Kicked) {
                    p.state |= kKick;
                    ++p.count.kick;
                    referee_.ballKicked(*this, p);
                } else {
                    p.state |= kKickFault;
                    if (held_by_me) w.ball_holder = index;
                    referee_.kickAttempted(*this, p);
                }
            } else if constexpr (std::is_same_v<T, cmd::LongKick>) {
                // parsed, no effect (rcssserver 19)
            } else if constexpr (std::is_same_v<T, cmd::Catch>) {
                if (!p.goalie) {
                    p.state |= kCatchFault;
                    return;
                }
                if (bodyBlocked(p)) return;
                p.body_slot_used = true;
                const bool may_catch = w.mode == PlayMode::PlayOn || isPenaltyMode(w.mode);
                if (!may_catch || p.catch_ban > 0 || w.ball_holder >= 0) {
                    p.state |= kCatchFault;
                    return;
                }
                p.catch_ban = sp.catch_ban_cycle;
                const auto outcome = physics::goalieCatch(p.body, w.ball, sp, v.dir, w.rng);
                if (outcome == physics::CatchOutcome::Caught) {
                    // Only successful catches are counted (goalie_catch).
                    ++p.count.catch_;
                    p.state |= kCatch;
                    w.ball_holder = index;
                    w.ball_just_caught = true;
                    p.goalie_moves = 0;
                    referee_.ballCaught(*this, p);
                } else {
                    p.state |= kCatchFault;
                    if (outcome == physics::CatchOutcome::Missed) referee_.ballPunched(*this, p);
                }
            } else if constexpr (std::is_same_v<T, cmd::Move>) {
                const bool holding = w.ball_holder == index &&
                                     (w.mode == PlayMode::FreeKick_L || w.mode == PlayMode::FreeKick_R);
                if (holding) {
                    if (bodyBlocked(p)) return;
                    ++p.count.move;
                    if (p.goalie_moves >= sp.goalie_max_moves) {
                        send(id, "(error too_many_moves)");
                        return;
                    }
                    p.body_slot_used = true;
                    ++p.goalie_moves;
                    p.body.pos = core::Vec2(v.x * p.side, v.y * p.side);
                    p.body.vel = core::Vec2::Zero();
                    w.ball.pos = p.body.pos + core::polar(p.body.type->player_size + sp.ball_size, p.body.body);
                    w.ball.vel = core::Vec2::Zero();
                    return;
                }
                if (!moveAllowed(w.mode) || bodyBlocked(p)) return;
                p.body_slot_used = true;
                ++p.count.move;
                if (w.mode == PlayMode::BeforeKickOff && sp.forbid_kick_off_offside &&
                    v.x >= -p.body.type->player_size)
                    send(id, "(warning moving_to_opponent_field)");
                p.body.pos = core::Vec2(v.x * p.side, v.y * p.side);
                p.body.vel = core::Vec2::Zero();
                resolveTrainerOverlaps(index);
            } else if constexpr (std::is_same_v<T, cmd::Tackle>) {
                if (bodyBlocked(p)) return;
                p.body_slot_used = true;
                ++p.count.tackle;
                p.tackle_cycles = sp.tackle_cycles;
                bool opponent_has_ball = false;
                for (const Player& o : w.players) {
                    if (o.enabled && o.side != p.side &&
                        (w.ball.pos - o.body.pos).norm() <= o.body.type->kickableArea(sp))
                        opponent_has_ball = true;
                }
                const bool foul = v.foul.value_or(false) && opponent_has_ball;
                const bool playable = !kickForbidden(w.mode) || w.mode == PlayMode::CatchFault_L ||
                                      w.mode == PlayMode::CatchFault_R;
                const auto r = physics::tackle(p.body, w.ball, sp, v.power_or_dir, foul, playable, w.rng);
                if (r.success) {
                    p.state |= kTackle;
                    if (playable) {
                        if (w.ball_holder >= 0) w.ball_holder = -1;
                        referee_.ballKicked(*this, p);
                    }
                } else {
                    p.state |= kTackleFault;
                    if (playable) referee_.kickAttempted(*this, p);
                }
                // A successful intentional foul does not freeze the tackler (reference 3.3).
                if (r.success && foul) p.tackle_cycles = 0;
                referee_.tackleTaken(*this, p, foul);
            } else if constexpr (std::is_same_v<T, cmd::Say>) {
                if (static_cast<int>(v.message.size()) > sp.say_msg_size) return;
                ++p.count.say;
                audio_.playerSaid(index, v.message);
                if (rcg_ && w.mode != PlayMode::BeforeKickOff && w.mode != PlayMode::TimeOver)
                    rcg_->message(w, 1, "((player " + w.teams[p.sideIndex()].name + " " + std::to_string(p.unum) +
                                            ") " + v.message + ")");
                for (const auto& [cid, ci] : clients_)
                    if (ci.kind == ClientKind::Trainer && ci.ear)
                        send(cid, Audio::playerToTrainer(w.time, w, p, v.message));
            } else if constexpr (std::is_same_v<T, cmd::ChangeView>) {
                // v18+ clients are in synch-see mode: low quality is refused silently.
                if (v.quality && *v.quality == cmd::ViewQuality::Low && p.synch_see) return;
                p.view_width = v.width;
                ++p.count.change_view;
                if (!v.quality) {
                    const double half = viewAngle(w, p) / 2.0;
                    p.focus_dir = std::clamp(p.focus_dir, -half, half);
                }
            } else if constexpr (std::is_same_v<T, cmd::ChangeFocus>) {
                const double half = viewAngle(w, p) / 2.0;
                p.focus_dist = std::clamp(p.focus_dist + v.dist, 0.0, 40.0);
                p.focus_dir = std::clamp(core::normalizeAngle(p.focus_dir + core::deg2rad(v.dir)), -half, half);
                ++p.count.change_focus;
            } else if constexpr (std::is_same_v<T, cmd::PointTo>) {
                // rcssserver 19 keeps the current point until it expires (turn_neck_view).
                if (v.off) return;
                if (p.arm_movable > 0) return;
                p.arm_pointing = true;
                p.arm_target = p.body.pos + core::polar(v.dist, p.body.body + p.body.neck + core::deg2rad(v.dir));
                p.arm_movable = sp.point_to_ban;
                p.arm_expires = sp.point_to_duration;
                ++p.count.pointto;
            } else if constexpr (std::is_same_v<T, cmd::AttentionTo>) {
                if (v.off) {
                    p.attention_side = 0;
                    p.attention_unum = 0;
                    ++p.count.attentionto;
                    return;
                }
                int side = 0;
                const std::string& t = v.team;
                if (t == "our") side = p.side;
                else if (t == "opp") side = -p.side;
                else if (t == "l" || t == "left") side = 1;
                else if (t == "r" || t == "right") side = -1;
                else side = w.sideOfTeam(t);
                if (side == 0 || v.unum < 1 || v.unum > 11) {
                    send(id, "(error illegal_command_form)");
                    return;
                }
                const Player& target = w.player(side, v.unum);
                if (&target == &p || !target.enabled) return;
                p.attention_side = side;
                p.attention_unum = v.unum;
                ++p.count.attentionto;
            } else if constexpr (std::is_same_v<T, cmd::SenseBody>) {
                send(id, senseBodyMessage(w, p));
            } else if constexpr (std::is_same_v<T, cmd::Score>) {
                const int our = p.sideIndex();
                send(id, "(score " + std::to_string(w.time) + " " + std::to_string(w.teams[our].score) +
                             " " + std::to_string(w.teams[1 - our].score) + ")");
            } else if constexpr (std::is_same_v<T, cmd::Bye>) {
                p.enabled = false;
                p.client = kNoClient;
                p.body.pos = parkingSpot(p.side, p.unum);
                p.body.vel = p.body.accel = core::Vec2::Zero();
                if (w.ball_holder == index) w.ball_holder = -1;
                clients_.erase(id);
            } else if constexpr (std::is_same_v<T, cmd::Done>) {
                clients_[id].done = true;
            } else if constexpr (std::is_same_v<T, cmd::SynchSee>) {
                p.synch_see = true;
                send(id, "(ok synch_see)");
            } else if constexpr (std::is_same_v<T, cmd::GaussianSee>) {
                p.gaussian_see = true;
                send(id, "(ok gaussian_see)");
            } else if constexpr (std::is_same_v<T, cmd::Compression>) {
                if (v.level == 0) send(id, "(ok compression 0)");
                else send(id, "(warning compression_unsupported)");
            } else if constexpr (std::is_same_v<T, cmd::Clang>) {
                send(id, "(ok clang (ver " + std::to_string(v.min) + " " + std::to_string(v.max) + "))");
            } else if constexpr (std::is_same_v<T, cmd::Ear>) {
                bool our = true, opp = true;
                if (!v.team.empty()) {
                    int side = 0;
                    if (v.team == "our") side = p.side;
                    else if (v.team == "opp") side = -p.side;
                    else if (v.team == "l" || v.team == "left") side = 1;
                    else if (v.team == "r" || v.team == "right") side = -1;
                    else side = w.sideOfTeam(v.team);
                    if (side == 0) {
                        send(id, "(error no team with name " + v.team + ")");
                        return;
                    }
                    our = side == p.side;
                    opp = !our;
                }
                const bool complete = !v.partial || !*v.partial;
                const bool partial = !v.partial || *v.partial;
                if (our) {
                    if (complete) p.ear_our_complete = v.on;
                    if (partial) p.ear_our_partial = v.on;
                }
                if (opp) {
                    if (complete) p.ear_opp_complete = v.on;
                    if (partial) p.ear_opp_partial = v.on;
                }
            }
        },
        c);
}

}  // namespace fuzzball::server
