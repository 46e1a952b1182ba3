// Simulation: sessions, sensor phase, think/done and the GameControl the referee uses.
// Command execution lives in protocol/, the step in step.cpp.
#include "server/simulation.hpp"

#include <algorithm>
#include <ctime>

#include "core/sexp.hpp"
#include "server/log/rcg_writer.hpp"
#include "server/log/rcl_writer.hpp"
#include "server/monitor/monitor.hpp"
#include "server/physics/physics.hpp"
#include "server/sensors/body_sensor.hpp"
#include "server/sensors/global_view.hpp"
#include "server/sensors/visual_sensor.hpp"

namespace fuzzball::server {

using core::PlayMode;

Simulation::Simulation(const SimulationOptions& options, Outbox& outbox)
    : world_(options.sp, options.pp, options.seed), outbox_(outbox),
      order_commands_(options.order_commands), visual_clock_(options.sp),
      classic_see_phase_(options.classic_see_phase) {
    world_.penalty_goal = options.penalty_goal;
    world_.penalty_first = options.penalty_first;
    world_.keepaway_spots = options.keepaway_spots;
    kick_off_wait_ = std::max(0, world_.sp.kick_off_wait);
    connect_wait_ = std::max(0, world_.sp.connect_wait);
    game_over_wait_ = world_.sp.game_over_wait;
    if (options.write_logs) {
        const std::time_t start = options.start_time ? options.start_time : std::time(nullptr);
        rcg_ = std::make_unique<RcgWriter>(world_, start);
        rcl_ = std::make_unique<RclWriter>(world_, start);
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
            return world_.team(p.side).name + "_" + std::to_string(p.unum);
        }
        case ClientKind::Trainer: return "Coach";
        case ClientKind::OnlineCoach:
            return world_.team(info.side).name + "_Coach";
        case ClientKind::Monitor: return "Monitor";
    }
    return "?";
}

void Simulation::logRecv(const std::string& who, std::string_view text) {
    if (!rcl_ && !rcg_) return;
    const size_t nul = text.find('\0');
    std::string line = "Recv " + who + ": ";
    line += text.substr(0, nul);
    if (rcl_) rcl_->line(world_, line);
    // record_messages: player traffic on the log board (not after time_over).
    if (rcg_ && world_.mode != PlayMode::TimeOver) rcg_->message(world_, 2, line);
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
        const PlayMode own_fk = g.side == Side::Left ? PlayMode::FreeKick_L : PlayMode::FreeKick_R;
        if (mode != own_fk) w.ball_holder = -1;
    }
    w.mode = mode;
    if (mode == PlayMode::PlayOn) w.last_play_on_start = w.time;
    switch (mode) {
        case PlayMode::KickOff_L: case PlayMode::KickIn_L: case PlayMode::FreeKick_L:
        case PlayMode::IndFreeKick_L: case PlayMode::CornerKick_L: case PlayMode::GoalKick_L:
        case PlayMode::IllegalDefense_R:
            w.kick_off_side = Side::Left;
            break;
        case PlayMode::KickOff_R: case PlayMode::KickIn_R: case PlayMode::FreeKick_R:
        case PlayMode::IndFreeKick_R: case PlayMode::CornerKick_R: case PlayMode::GoalKick_R:
        case PlayMode::IllegalDefense_L:
            w.kick_off_side = Side::Right;
            break;
        case PlayMode::DropBall: w.kick_off_side = Side::Neutral; break;
        default: break;
    }
    if (mode != PlayMode::AfterGoal_L && mode != PlayMode::AfterGoal_R)
        refereeSay(core::playModeName(mode));
    referee_.playModeChanged(*this, mode);
}

void Simulation::placeLooseBall(Side kicker, const core::Vec2& pos) {
    world_.ball_holder = -1;
    placeBall(kicker, pos);
}

void Simulation::placeBall(Side kicker, const core::Vec2& pos) {
    world_.ball.pos = pos;
    world_.ball.vel = core::Vec2::Zero();
    world_.ball.accel = core::Vec2::Zero();
    world_.kick_off_side = kicker;
}

void Simulation::movePlayer(int index, const core::Vec2& pos) {
    world_.players[static_cast<size_t>(index)].body.pos = pos;
}

void Simulation::placePlayerAtRest(int index, const core::Vec2& pos) {
    PlayerBody& body = world_.players[static_cast<size_t>(index)].body;
    body.pos = pos;
    body.vel = body.accel = core::Vec2::Zero();
}

void Simulation::holdFouledPlayer(int index) {
    Player& p = world_.players[static_cast<size_t>(index)];
    p.foul_cycles = world_.sp.foul_cycles;
    p.slots.lockBody();  // no body command for the rest of this cycle either
}

void Simulation::giveYellowCard(int index) {
    world_.players[static_cast<size_t>(index)].state |= kYellowCard;
}

void Simulation::sendOff(int index) {
    Player& p = world_.players[static_cast<size_t>(index)];
    p.state = (p.state & ~static_cast<uint32_t>(kYellowCard)) | kRedCard;
    // Disabled and parked as after (bye); the connection stays so that a reconnect is
    // refused with red_carded_player.
    p.enabled = false;
    p.body.pos = parkingSpot(p.side, p.unum);
    p.body.vel = p.body.accel = core::Vec2::Zero();
    p.foul_cycles = p.tackle_cycles = 0;
    if (world_.ball_holder == index) world_.ball_holder = -1;
}

void Simulation::addGoal(Side scorer) { ++world_.team(scorer).score; }

void Simulation::recordPenaltyKick(Side taker, bool scored) {
    Team& t = world_.team(taker);
    ++(scored ? t.pen_score : t.pen_miss);
}

void Simulation::setPenaltyWinner(Side winner) { world_.team(winner).pen_won = true; }

void Simulation::refereeSay(std::string_view message) {
    const std::string to_player = Audio::refereeToPlayer(world_.time, message);
    sendToPlayers(to_player);
    for (const auto& [id, c] : clients_) {
        if (c.kind == ClientKind::Trainer && c.ear) send(id, Audio::refereeToTrainer(world_.time, message));
        // Online coaches hear the referee as the players do (rcssserver: at once, in the
        // players' form); the coach leaves on time_over.
        if (c.kind == ClientKind::OnlineCoach) send(id, to_player);
    }
    const std::string logged = "(referee " + std::string(message) + ")";
    if (rcl_) rcl_->line(world_, logged);
    if (rcg_ && world_.mode != PlayMode::BeforeKickOff && world_.mode != PlayMode::TimeOver)
        rcg_->message(world_, 1, logged);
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
    if (info.kind == ClientKind::Player) {
        if (info.player < 0) return;
        core::ParsedCommands parsed = core::parsePlayerCommands(text);
        if (!order_commands_) {
            executeDatagram(id, text, parsed);
            return;
        }
        // The synch timer steps once everyone is done; a player who leaves is done too.
        for (const core::PlayerCommand& c : parsed.commands)
            if (std::holds_alternative<core::cmd::Done>(c) || std::holds_alternative<core::cmd::Bye>(c))
                info.done = true;
        held_.push_back(HeldDatagram{info.player, id, std::string(text), std::move(parsed)});
        return;
    }
    releaseHeld();  // the other clients' datagrams keep their place among the players'
    logRecv(clientName(info), text);
    if (info.kind == ClientKind::Monitor) {
        receiveMonitor(id, text);
        return;
    }
    if (info.kind == ClientKind::Trainer) {
        const core::ParsedTrainerCommands parsed = core::parseTrainerCommands(text);
        for (const core::TrainerCommand& c : parsed.commands) executeTrainer(id, info, c);
        if (parsed.error)
            send(id, parsed.error->unknown_command ? "(error unknown_command)" : "(error illegal_command_form)");
        return;
    }
    receiveOnlineCoach(id, info, text);
}

void Simulation::executeDatagram(ClientId id, std::string_view text, const core::ParsedCommands& parsed) {
    auto it = clients_.find(id);
    if (it == clients_.end() || it->second.player < 0) return;
    ClientInfo& info = it->second;
    logRecv(clientName(info), text);
    const bool terminated = !text.empty() && text.find('\0') != std::string_view::npos;
    const double version = info.version;
    for (const core::PlayerCommand& c : parsed.commands) {
        Player& p = world_.players[info.player];
        if (!p.enabled || p.client != id) return;  // (bye) ended the session
        executePlayer(id, p, info, c);
    }
    if (!clients_.count(id)) return;
    if (parsed.error) send(id, "(error illegal_command_form)");
    if (!terminated && version >= 8.0) send(id, "(warning message_not_null_terminated)");
}

void Simulation::releaseHeld() {
    if (held_.empty()) return;
    std::vector<HeldDatagram> held;
    held.swap(held_);
    std::stable_sort(held.begin(), held.end(),
                     [](const HeldDatagram& a, const HeldDatagram& b) { return a.player < b.player; });
    for (const HeldDatagram& h : held) executeDatagram(h.id, h.text, h.parsed);
}

// ---- sensor phase -----------------------------------------------------------------------

void Simulation::sendSensors() {
    World& w = world_;
    for (Player& p : w.players) {
        if (!p.enabled || p.client == kNoClient) continue;
        send(p.client, senseBodyMessage(w, p));
        if (p.side == Side::Left ? w.sp.fullstate_l : w.sp.fullstate_r) send(p.client, fullstateMessage(w, p));
    }
    audio_.deliver(w, [&](int li, const std::string& msg) {
        const Player& l = w.players[li];
        if (l.client != kNoClient) send(l.client, msg);
    });
    sendDueSees(true);
    for (const auto& [id, c] : clients_)
        if (c.kind != ClientKind::Player && c.eye) send(id, seeGlobalMessage(w));
    // Per-cycle flags were reported; the next think phase starts clean (they stay visible to
    // the visual ticks until the next step).
    constexpr uint32_t per_cycle = kKick | kKickFault | kCatch | kCatchFault | kTackle | kTackleFault;
    for (Player& p : w.players) {
        p.shown_state = p.state & per_cycle;
        p.state &= ~per_cycle;
        p.collided_ball = p.collided_player = p.collided_post = false;
    }
}

void Simulation::sendVisualTick() { sendDueSees(false); }

// The players on one see timing (synch_see after the sensors, or the classic visual ticks)
// count one more step or tick; those whose counter reaches their interval get a see.
void Simulation::sendDueSees(bool synch_see) {
    World& w = world_;
    for (Player& p : w.players) {
        if (!p.enabled || p.client == kNoClient || p.synch_see != synch_see) continue;
        if (++p.see_counter >= seeInterval(p)) {
            p.see_counter = 0;
            physics::Rng rng = w.noise(Noise::See, World::index(p.side, p.unum));
            send(p.client, seeMessage(w, p, rng));
        }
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

void Simulation::sendKeepAlive() {
    for (const Player& p : world_.players)
        if (p.enabled && p.client != kNoClient && p.synch_see) send(p.client, "(ok synch_see)");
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

namespace fuzzball::server {

std::string Simulation::gameLogPath() const { return rcg_ && !rcg_->path().empty() ? rcg_->path() : std::string(); }
std::string Simulation::textLogPath() const { return rcl_ && !rcl_->path().empty() ? rcl_->path() : std::string(); }

}  // namespace fuzzball::server

namespace fuzzball::server {

void Simulation::sendMonitors() {
    std::string v5, v4;
    for (const auto& [id, c] : clients_) {
        if (c.kind != ClientKind::Monitor) continue;
        std::string& show = c.version >= 5 ? v5 : v4;
        if (show.empty()) show = monitorShow(world_, static_cast<int>(c.version));
        send(id, show);
    }
}

void Simulation::receiveMonitor(ClientId id, std::string_view text) {
    auto doc = core::SexpDocument::parse(text.substr(0, text.find('\0')));
    if (!doc) return;
    for (const core::Sexp& e : doc->roots()) {
        if (!e.isList()) continue;
        if (e.head() == "dispstart") {
            if (world_.mode == PlayMode::BeforeKickOff) kickOff();
        } else if (e.head() == "dispbye") {
            clients_.erase(id);
            return;
        }
        // dispfoul / dispplayer / dispdiscard / dispcard and trainer commands: not offered.
    }
}

}  // namespace fuzzball::server
