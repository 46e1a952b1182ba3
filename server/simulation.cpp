// Simulation: sessions, sensor phase, think/done and the GameControl the referee uses.
// Command execution lives in protocol/, the step in step.cpp.
#include "server/simulation.hpp"

#include <algorithm>

#include "server/log/rcg_writer.hpp"
#include "server/log/rcl_writer.hpp"
#include "server/physics/physics.hpp"
#include "server/sensors/body_sensor.hpp"
#include "server/sensors/global_view.hpp"
#include "server/sensors/visual_sensor.hpp"

namespace fuzzball::server {

using core::PlayMode;

Simulation::Simulation(const SimulationOptions& options, Outbox& outbox)
    : world_(options.sp, options.pp, options.seed), outbox_(outbox) {
    if (options.write_logs) {
        rcg_ = std::make_unique<RcgWriter>(world_);
        rcl_ = std::make_unique<RclWriter>(world_);
    }
}

Simulation::~Simulation() { finish(); }

void Simulation::finish() {
    if (finished_) return;
    finished_ = true;
    if (rcg_) rcg_->close(world_);
    if (rcl_) rcl_->close(world_);
}

int Simulation::connectedPlayers() const {
    return static_cast<int>(std::count_if(world_.players.begin(), world_.players.end(),
                                          [](const Player& p) { return p.enabled; }));
}

std::string Simulation::clientName(const ClientInfo& info) const {
    switch (info.kind) {
        case ClientKind::Player: {
            const Player& p = world_.players[info.player];
            return world_.teams[p.sideIndex()].name + "_" + std::to_string(p.unum);
        }
        case ClientKind::Trainer: return "Coach";
        case ClientKind::OnlineCoach:
            return world_.teams[info.side > 0 ? 0 : 1].name + "_Coach";
    }
    return "?";
}

void Simulation::logRecv(const std::string& who, std::string_view text) {
    if (!rcl_) return;
    const size_t nul = text.find('\0');
    std::string line = "Recv " + who + ": ";
    line += text.substr(0, nul);
    rcl_->line(world_, line);
}

void Simulation::sendToPlayers(std::string_view msg) {
    for (const Player& p : world_.players)
        if (p.enabled && p.client != kNoClient) send(p.client, msg);
}

// ---- GameControl ------------------------------------------------------------------------

void Simulation::changePlayMode(PlayMode mode) {
    World& w = world_;
    if (w.ball_holder >= 0) {
        const Player& g = w.players[w.ball_holder];
        const PlayMode own_fk = g.side > 0 ? PlayMode::FreeKick_L : PlayMode::FreeKick_R;
        if (mode != own_fk) w.ball_holder = -1;
    }
    w.mode = mode;
    if (mode != PlayMode::AfterGoal_L && mode != PlayMode::AfterGoal_R)
        refereeSay(core::playModeName(mode));
    referee_.playModeChanged(*this, mode);
}

void Simulation::refereeSay(std::string_view message) {
    const std::string to_player = Audio::refereeToPlayer(world_.time, message);
    sendToPlayers(to_player);
    for (const auto& [id, c] : clients_)
        if (c.kind == ClientKind::Trainer && c.ear) send(id, Audio::refereeToTrainer(world_.time, message));
    if (rcl_) rcl_->line(world_, "(referee " + std::string(message) + ")");
}

void Simulation::recoverAll(bool restore_recovery) {
    for (Player& p : world_.players) {
        if (!p.enabled) continue;
        if (restore_recovery) {
            physics::recoverAll(p.body, world_.sp);
        } else {
            p.body.capacity = world_.sp.stamina_capacity;
        }
    }
}

bool Simulation::refereeActive() const {
    // A trainer without coach_w_referee runs the game alone.
    return !world_.sp.coach || world_.sp.coach_w_referee;
}

// ---- datagrams on a client's own socket -------------------------------------------------

void Simulation::receive(ClientId id, std::string_view text) {
    auto it = clients_.find(id);
    if (it == clients_.end()) return;
    ClientInfo& info = it->second;
    logRecv(clientName(info), text);
    const bool terminated = !text.empty() && text.find('\0') != std::string_view::npos;
    if (info.kind == ClientKind::Player) {
        if (info.player < 0) return;
        const double version = info.version;
        const core::ParsedCommands parsed = core::parsePlayerCommands(text);
        for (const core::PlayerCommand& c : parsed.commands) {
            Player& p = world_.players[info.player];
            if (!p.enabled || p.client != id) return;  // (bye) ended the session
            executePlayer(id, p, info, c);
        }
        if (!clients_.count(id)) return;
        if (parsed.error) send(id, "(error illegal_command_form)");
        if (!terminated && version >= 8.0)
            send(id, "(warning message_not_null_terminated)");
        return;
    }
    if (info.kind == ClientKind::Trainer) {
        const core::ParsedTrainerCommands parsed = core::parseTrainerCommands(text);
        for (const core::TrainerCommand& c : parsed.commands) executeTrainer(id, info, c);
        if (parsed.error)
            send(id, parsed.error->unknown_command ? "(error unknown_command)" : "(error illegal_command_form)");
        return;
    }
    // Online coach: only (done) and (say ...) for now; CLANG is refused politely.
    const core::ParsedTrainerCommands parsed = core::parseTrainerCommands(text);
    for (const core::TrainerCommand& c : parsed.commands) {
        if (std::holds_alternative<core::trainer::Done>(c)) info.done = true;
        else if (const auto* s = std::get_if<core::trainer::Say>(&c)) audio_.trainerSaid(s->message);
        else send(id, "(error unknown_command)");
    }
    if (parsed.error) send(id, "(error illegal_command_form)");
}

// ---- sensor phase -----------------------------------------------------------------------

void Simulation::sendSensors() {
    World& w = world_;
    for (Player& p : w.players) {
        if (!p.enabled || p.client == kNoClient) continue;
        send(p.client, senseBodyMessage(w, p));
        if (p.side > 0 ? w.sp.fullstate_l : w.sp.fullstate_r) send(p.client, fullstateMessage(w, p));
    }
    audio_.deliver(w, w.rng, [&](int li, const std::string& msg) {
        const Player& l = w.players[li];
        if (l.client != kNoClient) send(l.client, msg);
    });
    for (Player& p : w.players) {
        if (!p.enabled || p.client == kNoClient) continue;
        if (++p.see_counter >= seeInterval(p)) {
            p.see_counter = 0;
            send(p.client, seeMessage(w, p, w.rng));
        }
    }
    for (const auto& [id, c] : clients_)
        if (c.kind != ClientKind::Player && c.eye) send(id, seeGlobalMessage(w));
    // Per-cycle flags were reported; the next think phase starts clean.
    for (Player& p : w.players) {
        p.state &= ~(kKick | kKickFault | kCatch | kCatchFault | kTackle | kTackleFault);
        p.collided_ball = p.collided_player = p.collided_post = false;
    }
}

void Simulation::sendThink() {
    for (auto& [id, c] : clients_) {
        const bool player = c.kind == ClientKind::Player && c.player >= 0 && world_.players[c.player].enabled;
        if (player || (c.kind != ClientKind::Player && c.eye)) {
            c.done = false;
            send(id, "(think)");
        } else {
            c.done = true;
        }
    }
}

bool Simulation::allDone() const {
    for (const auto& [id, c] : clients_) {
        (void)id;
        if (c.kind == ClientKind::Player && (c.player < 0 || !world_.players[c.player].enabled)) continue;
        if (c.kind != ClientKind::Player && !c.eye) continue;
        if (!c.done) return false;
    }
    return true;
}

}  // namespace fuzzball::server
