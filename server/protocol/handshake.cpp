// Connection handshakes (reference 1.2-1.9): player init / reconnect with rcssserver's exact
// replies and errors, trainer and online-coach init, and the parameter burst.
#include <cctype>

#include "core/sexp.hpp"
#include "server/physics/physics.hpp"
#include "server/simulation.hpp"

namespace fuzzball::server {

using core::PlayMode;

namespace {

bool teamCharOk(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+';
}

}  // namespace

// Each parameter goes to clients of its protocol version and later.
void Simulation::sendInitBurst(ClientId id, double version, bool player) {
    const int v = static_cast<int>(version);
    send(id, core::serializeServerParams(world_.sp, v));
    send(id, core::serializePlayerParams(world_.pp, v));
    for (const core::PlayerType& t : world_.types) send(id, core::serializePlayerType(t, v));
    if (!player) return;
    const Player& self = world_.players[clients_.at(id).player];
    for (const Player& p : world_.players) {
        if (!p.enabled || p.type_id == 0 || &p == &self) continue;
        if (p.side == self.side)
            send(id, "(change_player_type " + std::to_string(p.unum) + " " + std::to_string(p.type_id) + ")");
        else
            send(id, "(change_player_type " + std::to_string(p.unum) + ")");
    }
    if (version >= 18.0) send(id, "(ok synch_see)");
}

bool Simulation::connectPlayer(ClientId id, std::string_view text) {
    releaseHeld();
    auto doc = core::SexpDocument::parse(text);
    if (!doc || doc->roots().empty() || !doc->roots()[0].isList()) {
        send(id, "(error unknown_command)");
        return false;
    }
    const core::Sexp e = doc->roots()[0];
    if (e.head() == "reconnect") return reconnectPlayer(id, e);
    if (e.head() == "dispinit") return connectMonitor(id, e);
    if (e.head() != "init") {
        send(id, "(error unknown_command)");
        return false;
    }
    if (e.size() < 2 || !e[1].isAtom()) {
        send(id, "(error illegal_teamname)");
        return false;
    }
    const std::string team(e[1].text());
    bool name_ok = team.size() <= 15 && !team.empty();
    for (char c : team) name_ok = name_ok && teamCharOk(c);
    if (!name_ok) {
        send(id, "(error illegal_teamname_or_too_long_teamname)");
        return false;
    }
    double version = 3.0;
    bool goalie = false;
    for (size_t i = 2; i < e.size(); ++i) {
        const core::Sexp o = e[i];
        if (o.isList() && o.head() == "version" && o.size() == 2) {
            auto v = core::parseNumber(o[1].text());
            if (!v || !o[1].isAtom()) {
                send(id, "(error illegal_command_form)");
                return false;
            }
            version = *v;
        } else if (o.isList() && o.head() == "goalie" && o.size() == 1) {
            goalie = true;
        } else {
            send(id, "(error illegal_command_form)");
            return false;
        }
    }
    World& w = world_;
    if ((!w.sp.fixed_teamname_l.empty() && team == w.sp.fixed_teamname_l) ||
        (!w.sp.fixed_teamname_r.empty() && team == w.sp.fixed_teamname_r)) {
        send(id, "(error conflict_with_fixed_teamname)");
        return false;
    }
    Side side = w.sideOfTeam(team);
    if (side == Side::Neutral) {
        if (w.teams[0].name.empty()) side = Side::Left;
        else if (w.teams[1].name.empty()) side = Side::Right;
        else {
            send(id, "(error no_more_team)");
            return false;
        }
    }
    // Only the protocol versions whose message formats we produce (15..19).
    int slot = -1;
    bool has_goalie = false;
    for (int u = 1; u <= 11; ++u) {
        const Player& p = w.player(side, u);
        if (p.enabled && p.goalie) has_goalie = true;
        if (!p.enabled && p.client == kNoClient && slot < 0) slot = u;
    }
    if (slot < 0 || version < 15.0 || version >= 20.0 || (goalie && has_goalie)) {
        send(id, "(error no_more_player_or_goalie_or_illegal_client_version)");
        return false;
    }
    Team& t = w.team(side);
    t.name = team;
    Player& p = w.player(side, slot);
    p.enabled = true;
    p.client = id;
    p.goalie = goalie;
    p.version = version;
    // Only v18+ clients are switched to synch_see at once; older ones see on the classic
    // timing until they send (synch_see).
    p.synch_see = version >= 18.0;
    w.setType(p, 0);
    p.body.pos = parkingSpot(side, slot);
    p.body.vel = p.body.accel = core::Vec2::Zero();
    // rcssserver commits body 180 for the right side, but the pending angle stays 0 and the
    // first step copies it (reference 1.8).
    p.body.body = side == Side::Left ? 0.0 : core::kPi;
    p.body.body_pending = 0.0;
    p.body.neck = p.body.neck_pending = 0.0;
    physics::recoverAll(p.body, w.sp);
    ClientInfo info;
    info.kind = ClientKind::Player;
    info.player = World::index(side, slot);
    info.version = version;
    clients_[id] = info;
    logRecv(clientName(info), text);
    send(id, "(init " + std::string(1, p.sideChar()) + " " + std::to_string(slot) + " " +
                 std::string(core::playModeName(w.mode)) + ")");
    sendInitBurst(id, version, true);
    return true;
}

bool Simulation::repeatInit(ClientId id, std::string_view text) {
    releaseHeld();
    auto it = clients_.find(id);
    if (it == clients_.end() || it->second.kind != ClientKind::Player) return false;
    auto doc = core::SexpDocument::parse(text);
    if (!doc || doc->roots().empty() || !doc->roots()[0].isList()) return false;
    const core::Sexp e = doc->roots()[0];
    if (e.head() != "init" || e.size() < 2 || !e[1].isAtom()) return false;
    const Player& p = world_.players[it->second.player];
    if (e[1].text() != world_.team(p.side).name) return false;
    logRecv(clientName(it->second), text);
    send(id, "(init " + std::string(1, p.sideChar()) + " " + std::to_string(p.unum) + " " +
                 std::string(core::playModeName(world_.mode)) + ")");
    sendInitBurst(id, it->second.version, true);
    return true;
}

bool Simulation::reconnectPlayer(ClientId id, const core::Sexp& e) {
    World& w = world_;
    if (w.mode == PlayMode::PlayOn) {
        send(id, "(error cannot_reconnect_while_playon)");
        return false;
    }
    if (e.size() != 3 || !e[1].isAtom()) {
        send(id, "(error illegal_command_form)");
        return false;
    }
    auto unum = e[2].toInt();
    const Side side = w.sideOfTeam(std::string(e[1].text()));
    if (!unum || side == Side::Neutral || *unum < 1 || *unum > 11) {
        send(id, "(error no_such_team_or_player)");
        return false;
    }
    Player& p = w.player(side, static_cast<int>(*unum));
    if (p.client == kNoClient && !p.enabled) {
        send(id, "(error no_such_team_or_player)");
        return false;
    }
    if (p.state & kRedCard) {
        send(id, "(error red_carded_player)");
        return false;
    }
    // The old session (if any) ends; the player keeps version, type and goalie flag.
    if (p.client != kNoClient) clients_.erase(p.client);
    p.client = id;
    p.enabled = true;
    ClientInfo info;
    info.kind = ClientKind::Player;
    info.player = World::index(side, p.unum);
    info.version = p.version;
    clients_[id] = info;
    send(id, "(reconnect " + std::string(1, p.sideChar()) + " " + std::string(core::playModeName(w.mode)) + ")");
    sendInitBurst(id, p.version, true);
    return true;
}

bool Simulation::connectMonitor(ClientId id, const core::Sexp& e) {
    // (dispinit version N): only the text protocols 3..5.
    if (e.size() != 3 || !e[1].is("version")) return false;
    auto v = e[2].toInt();
    if (!v || *v < 3 || *v > 5) return false;
    ClientInfo info;
    info.kind = ClientKind::Monitor;
    info.version = static_cast<double>(*v);
    clients_[id] = info;
    sendInitBurst(id, 999, false);
    return true;
}

bool Simulation::connectTrainer(ClientId id, std::string_view text) {
    releaseHeld();
    const core::ParsedTrainerCommands parsed = core::parseTrainerCommands(text);
    if (parsed.error || parsed.commands.size() != 1 ||
        !std::holds_alternative<core::trainer::Init>(parsed.commands[0])) {
        send(id, parsed.error && !parsed.error->unknown_command ? "(error illegal_command_form)"
                                                                : "(error unknown_command)");
        return false;
    }
    if (!world_.sp.coach && !world_.sp.coach_w_referee) {
        send(id, "(error connected_offline_coach_without_coach_mode)");
        return false;
    }
    for (const auto& [cid, c] : clients_) {
        (void)cid;
        if (c.kind == ClientKind::Trainer) {
            send(id, "(error already_have_offline_coach)");
            return false;
        }
    }
    ClientInfo info;
    info.kind = ClientKind::Trainer;
    info.version = std::get<core::trainer::Init>(parsed.commands[0]).version;
    clients_[id] = info;
    logRecv("Coach", text);
    send(id, "(init ok)");
    sendInitBurst(id, info.version, false);
    return true;
}

bool Simulation::connectOnlineCoach(ClientId id, std::string_view text) {
    releaseHeld();
    auto doc = core::SexpDocument::parse(text);
    if (!doc || doc->roots().empty() || doc->roots()[0].head() != "init" ||
        doc->roots()[0].size() < 2 || !doc->roots()[0][1].isAtom()) {
        send(id, "(error unknown_command)");
        return false;
    }
    const core::Sexp e = doc->roots()[0];
    double version = 3.0;
    std::string coach_name;
    for (size_t i = 2; i < e.size(); ++i) {
        if (e[i].isList() && e[i].head() == "version" && e[i].size() == 2) {
            auto v = core::parseNumber(e[i][1].text());
            if (v) version = *v;
        } else if (e[i].isAtom() && i == 2) {
            coach_name = std::string(e[i].text());  // (init TEAM COACHNAME (version V))
        }
    }
    if (version < 5.0 || version >= 20.0) {
        send(id, "(error illegal_client_version)");
        return false;
    }
    const Side side = world_.sideOfTeam(std::string(e[1].text()));
    if (side == Side::Neutral) {
        send(id, "(error no_such_team)");
        return false;
    }
    for (const auto& [cid, c] : clients_) {
        (void)cid;
        if (c.kind == ClientKind::OnlineCoach && c.side == side) {
            send(id, "(error already_have_coach)");
            return false;
        }
    }
    ClientInfo info;
    info.kind = ClientKind::OnlineCoach;
    info.version = version;
    info.side = side;
    clients_[id] = info;
    world_.team(side).coach_name = coach_name;
    logRecv(clientName(info), text);
    send(id, "(init " + std::string(sideText(side)) + " ok)");
    sendInitBurst(id, version, false);
    // the CLANG versions every connected player announced (both teams, as rcssserver does)
    if (version >= 8.0)
        for (const Player& p : world_.players)
            if (p.enabled && (p.clang_min != 0 || p.clang_max != 0)) sendClangVersions(id, p);
    return true;
}

}  // namespace fuzzball::server
