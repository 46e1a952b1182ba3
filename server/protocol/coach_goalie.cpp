// The online coach's (change_player_type UNUM goalie): one of its players becomes the team's
// goalie, as in rcssserver 19 (its trainer form is disabled there, so only the coach has it).
#include "server/simulation.hpp"

namespace fuzzball::server {

using core::PlayMode;

void Simulation::coachChangeToGoalie(ClientId id, const ClientInfo& info, const core::Sexp& unum_atom) {
    World& w = world_;
    const PlayMode m = w.mode;
    if (m == PlayMode::PlayOn) {
        send(id, "(warning cannot_change_goalie_while_playon)");
        return;
    }
    if (m == PlayMode::PenaltyReady_L || m == PlayMode::PenaltyReady_R || m == PlayMode::PenaltyTaken_L ||
        m == PlayMode::PenaltyTaken_R) {
        send(id, "(warning cannot_change_goalie_while_penalty_taken)");
        return;
    }
    const auto unum = unum_atom.toInt();
    Player* target = nullptr;
    for (int u = 1; u <= 11; ++u) {
        Player& p = w.player(info.side, u);
        if (!p.enabled) continue;
        if (p.goalie) {
            send(id, "(error goalie_already_exists)");
            return;
        }
        if (unum && *unum == u) target = &p;
    }
    if (!target) {
        send(id, "(warning no_such_player)");
        return;
    }
    target->goalie = true;
    broadcastGoalieChange(*target);
    send(id, "(ok change_player_type " + std::to_string(target->unum) + " goalie)");
}

// rcssserver tells only players and online coaches of protocol 16 and later.
void Simulation::broadcastGoalieChange(const Player& p) {
    const std::string msg = "(change_player_type " + std::string(1, p.sideChar()) + " " +
                            std::to_string(p.unum) + " goalie)";
    for (const Player& o : world_.players)
        if (o.enabled && o.client != kNoClient && o.version >= 16.0) send(o.client, msg);
    for (const auto& [cid, c] : clients_)
        if (c.kind == ClientKind::OnlineCoach && c.version >= 16.0) send(cid, msg);
}

}  // namespace fuzzball::server
