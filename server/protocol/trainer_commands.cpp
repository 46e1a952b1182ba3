// Trainer (offline coach) commands and their replies (reference section 9), kick-off and
// player-type changes.
#include <algorithm>
#include <cmath>

#include "core/field.hpp"
#include "server/physics/physics.hpp"
#include "server/sensors/global_view.hpp"
#include "server/simulation.hpp"

namespace fuzzball::server {

using core::PlayMode;
namespace tr = core::trainer;

void Simulation::changePlayerType(Player& p, int type) {
    world_.setType(p, type);
    p.substituted = true;
    physics::recoverAll(p.body, world_.sp);
    for (const Player& o : world_.players) {
        if (!o.enabled || o.client == kNoClient) continue;
        if (o.side == p.side)
            send(o.client, "(change_player_type " + std::to_string(p.unum) + " " + std::to_string(type) + ")");
        else
            send(o.client, "(change_player_type " + std::to_string(p.unum) + ")");
    }
}

void Simulation::trainerMovePlayer(ClientId id, const tr::MovePlayer& m) {
    World& w = world_;
    const Side side = w.sideOfTeam(m.team);
    if (side == Side::Neutral || m.unum < 1 || m.unum > 11 || !w.player(side, m.unum).enabled) {
        send(id, "(error illegal_object_form)");
        return;
    }
    Player& p = w.player(side, m.unum);
    p.body.pos = core::Vec2(m.x, m.y);
    if (m.dir) {
        p.body.body = core::normalizeAngle(core::deg2rad(*m.dir));
        p.body.body_pending = p.body.body;
    }
    // Without a velocity the player keeps his own (Stadium::movePlayer).
    if (m.vx && m.vy) p.body.vel = core::Vec2(*m.vx, *m.vy);
    resolveAllCollisions(ballHolder(), -1, ++w.trainer_moves);
    send(id, "(ok move)");
}

void Simulation::trainerSay(ClientId id, const ClientInfo& info, std::string_view message) {
    const std::string msg = Audio::trainerSayText(message, world_.sp.say_coach_msg_size);
    if (msg.empty()) {
        send(id, "(error illegal_command_form)");
        return;
    }
    audio_.trainerSaid(msg);
    if (info.ear) send(id, Audio::trainerToItself(world_.time, msg));
    send(id, "(ok say)");
}

void Simulation::executeTrainer(ClientId id, ClientInfo& info, const core::TrainerCommand& c) {
    World& w = world_;
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, tr::Init>) {
                send(id, "(error illegal_command_form)");
            } else if constexpr (std::is_same_v<T, tr::Start>) {
                if (w.mode == PlayMode::BeforeKickOff) kickOff();
                send(id, "(ok start)");
            } else if constexpr (std::is_same_v<T, tr::ChangeMode>) {
                auto m = core::playModeFromName(v.mode);
                if (!m || *m == PlayMode::Null || *m == PlayMode::MAX) {
                    send(id, "(error illegal_mode)");
                    return;
                }
                changePlayMode(*m);
                send(id, "(ok change_mode)");
            } else if constexpr (std::is_same_v<T, tr::MoveBall>) {
                w.ball.pos = core::Vec2(v.x, v.y);
                if (v.vx && v.vy) w.ball.vel = core::Vec2(*v.vx, *v.vy);
                else w.ball.vel = core::Vec2::Zero();
                w.ball.accel = core::Vec2::Zero();
                w.ball_holder = -1;
                send(id, "(ok move)");
            } else if constexpr (std::is_same_v<T, tr::MovePlayer>) {
                trainerMovePlayer(id, v);
            } else if constexpr (std::is_same_v<T, tr::Look>) {
                send(id, lookMessage(w));
            } else if constexpr (std::is_same_v<T, tr::TeamNames>) {
                std::string s = "(ok team_names";
                if (!w.teams[0].name.empty()) s += " (team l " + w.teams[0].name + ")";
                if (!w.teams[1].name.empty()) s += " (team r " + w.teams[1].name + ")";
                send(id, s + ")");
            } else if constexpr (std::is_same_v<T, tr::Recover>) {
                recoverAll(true);
                send(id, "(ok recover)");
            } else if constexpr (std::is_same_v<T, tr::CheckBall>) {
                namespace f = core::field;
                const core::Vec2 b = w.ball.pos;
                std::string where = "in_field";
                if (std::abs(b.x()) > f::kHalfLength + w.sp.ball_size &&
                    std::abs(b.y()) <= w.sp.goal_width / 2.0)
                    where = b.x() < 0 ? "goal_l" : "goal_r";
                else if (std::abs(b.x()) > f::kHalfLength + w.sp.ball_size ||
                         std::abs(b.y()) > f::kHalfWidth + w.sp.ball_size)
                    where = "out_of_field";
                send(id, "(ok check_ball " + std::to_string(w.time) + " " + where + ")");
            } else if constexpr (std::is_same_v<T, tr::Say>) {
                trainerSay(id, info, v.message);
            } else if constexpr (std::is_same_v<T, tr::Ear>) {
                info.ear = v.on;
                send(id, v.on ? "(ok ear on)" : "(ok ear off)");
            } else if constexpr (std::is_same_v<T, tr::Eye>) {
                info.eye = v.on;
                send(id, v.on ? "(ok eye on)" : "(ok eye off)");
            } else if constexpr (std::is_same_v<T, tr::ChangePlayerType>) {
                const Side side = w.sideOfTeam(v.team);
                if (side == Side::Neutral || v.unum < 1 || v.unum > 11 || !w.player(side, v.unum).enabled) {
                    send(id, "(warning no_such_player)");
                    return;
                }
                if (v.type < 0 || v.type >= static_cast<int>(w.types.size())) {
                    send(id, "(warning out_of_range_player_type)");
                    return;
                }
                send(id, "(ok change_player_type " + v.team + " " + std::to_string(v.unum) + " " +
                             std::to_string(v.type) + ")");
                changePlayerType(w.player(side, v.unum), v.type);
            } else if constexpr (std::is_same_v<T, tr::Done>) {
                info.done = true;
            }
        },
        c);
}

}  // namespace fuzzball::server
