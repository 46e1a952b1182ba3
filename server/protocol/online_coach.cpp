// The online coach (rcssserver's OnlineCoach): (done), (eye on|off), (say ...),
// (change_player_type UNUM TYPE|goalie) for its own team; what it says reaches its players,
// and the trainer with ear on, as rcssserver's CLANG queue delivers it.
#include <cctype>
#include <string>

#include "core/sexp.hpp"
#include "server/protocol/coach_say.hpp"
#include "server/simulation.hpp"

namespace fuzzball::server {

using core::PlayMode;

namespace {

// The command name as rcssserver's sscanf(" ( %127[-0-9a-zA-Z.+*/?<>_] ") reads it.
std::string_view commandName(std::string_view text) {
    size_t i = 0;
    auto space = [&] { while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i; };
    space();
    if (i >= text.size() || text[i] != '(') return {};
    ++i;
    space();
    const size_t b = i;
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) ||
                               std::string_view("-.+*/?<>_").find(text[i]) != std::string_view::npos))
        ++i;
    return text.substr(b, i - b);
}

const char* coachName(Side side) { return side == Side::Left ? "online_coach_left" : "online_coach_right"; }

}  // namespace

void Simulation::receiveOnlineCoach(ClientId id, ClientInfo& info, std::string_view text) {
    text = text.substr(0, text.find('\0'));
    if (commandName(text) == "say") {
        coachSay(id, info, text);
        return;
    }
    auto doc = core::SexpDocument::parse(text);
    if (!doc) {
        send(id, "(error illegal_command_form)");
        return;
    }
    for (const core::Sexp& e : doc->roots()) {
        if (!e.isList()) continue;
        const std::string_view h = e.head();
        if (h == "done") {
            info.done = true;
        } else if (h == "eye" && e.size() == 2) {
            info.eye = e[1].is("on");
            send(id, info.eye ? "(ok eye on)" : "(ok eye off)");
        } else if (h == "change_player_type" && e.size() == 3 && e[2].is("goalie")) {
            coachChangeToGoalie(id, info, e[1]);
        } else if (h == "change_player_type" && e.size() == 3) {
            coachChangePlayerType(id, info, e);
        } else {
            send(id, "(error unknown_command)");
        }
    }
}

void Simulation::coachChangePlayerType(ClientId id, const ClientInfo& info, const core::Sexp& e) {
    World& w = world_;
    auto unum = e[1].toInt();
    auto type = e[2].toInt();
    if (!unum || !type || *unum < 1 || *unum > 11 || !w.player(info.side, static_cast<int>(*unum)).enabled) {
        send(id, "(warning no_such_player)");
    } else if (*type < 0 || *type >= static_cast<int>(w.types.size())) {
        send(id, "(warning out_of_range_player_type)");
    } else if (w.mode == PlayMode::PlayOn) {
        send(id, "(warning cannot_sub_while_playon)");
    } else {
        changePlayerType(w.player(info.side, static_cast<int>(*unum)), static_cast<int>(*type));
        send(id, "(ok change_player_type " + std::to_string(*unum) + " " + std::to_string(*type) + ")");
    }
}

// From protocol 7 on a say is CLANG: a freeform one is queued (heard at the next step outside
// play_on, clang_mess_delay cycles later in play_on) within the windows and the count; the
// other CLANG messages are not parsed here. Before 7: the text at once, never in play_on.
void Simulation::coachSay(ClientId id, const ClientInfo& info, std::string_view text) {
    World& w = world_;
    Team& team = w.team(info.side);
    if (info.version < 7.0) {
        coachSayClassic(id, info, text);
        return;
    }
    const CoachSay say = parseCoachSay(text, w.sp.say_coach_msg_size);
    if (say.kind == CoachSayKind::OtherClang) {
        send(id, "(warning clang_not_supported)");
    } else if (say.kind == CoachSayKind::Unparsable) {
        send(id, "(error could_not_parse_say)");
    } else if (!freeformAllowed(w.mode, w.time, w.last_play_on_start, w.sp.freeform_wait_period,
                                w.sp.freeform_send_period)) {
        send(id, "(error cannot_say_freeform_while_playon)");
    } else if (team.freeform_said >= team.freeform_allowed && team.freeform_allowed >= 0) {
        send(id, "(error said_too_many_freeform_messages)");
    } else {
        ++team.freeform_said;
        team.coach_queue.push_back({w.time, say.text});
        send(id, "(ok say)");
    }
}

// rcssserver's pre-v7 coach say: the trainer's scan, heard by every player at once (its count
// is checked but never raised).
void Simulation::coachSayClassic(ClientId id, const ClientInfo& info, std::string_view text) {
    World& w = world_;
    const Team& team = w.team(info.side);
    if (w.mode == PlayMode::PlayOn) {
        send(id, "(warning cannot_say_while_playon)");
        return;
    }
    if (team.freeform_said >= team.freeform_allowed && team.freeform_allowed >= 0) {
        send(id, "(error said_too_many_messages)");
        return;
    }
    const size_t at = text.find("say");
    std::string_view rest = text.substr(at + 3);
    while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
    const std::string msg = Audio::trainerSayText(rest, w.sp.say_coach_msg_size);
    if (msg.empty()) {
        send(id, "(error illegal_command_form)");
        return;
    }
    sendToPlayers("(hear " + std::to_string(w.time) + " " + coachName(info.side) + " " + msg + ")");
    send(id, "(ok say)");
}

// At the start of a step (OnlineCoach::check_message_queue): every queued say that is due, in
// order, the left coach's first; each player of the coach's team hears it in the CLANG form he
// announced ((unsupported_clang) without one), the trainer with ear on quoted.
void Simulation::deliverCoachMessages() {
    World& w = world_;
    for (Side side : {Side::Left, Side::Right}) {
        auto& queue = w.team(side).coach_queue;
        size_t n = 0;
        while (n < queue.size() &&
               (w.mode != PlayMode::PlayOn || w.time - queue[n].time_recv >= w.sp.clang_mess_delay))
            ++n;
        for (size_t i = 0; i < n; ++i) {
            const std::string head = "(hear " + std::to_string(w.time) + " " + coachName(side) + " ";
            const std::string freeform = "(freeform \"" + queue[i].text + "\")";
            for (const Player& p : w.players)
                if (p.enabled && p.side == side && p.client != kNoClient)
                    send(p.client, head + (hearsFreeform(p.clang_min, p.clang_max) ? freeform : "(unsupported_clang)") + ")");
            for (const auto& [cid, c] : clients_)
                if (c.kind == ClientKind::Trainer && c.ear) send(cid, head + "\"" + freeform + "\")");
        }
        queue.erase(queue.begin(), queue.begin() + static_cast<long>(n));
    }
}

// Every game length (nr_normal_halfs halves) a coach with a limited count may say
// say_coach_cnt_max freeform messages more (Stadium::step).
void Simulation::awardFreeformSays() {
    World& w = world_;
    const int length = w.sp.nr_normal_halfs * w.sp.halfTimeCycles();
    if (w.stoppage != 0 || w.time <= 0 || length <= 0 || w.time % length != 0) return;
    for (Team& t : w.teams)
        if (t.freeform_allowed > 0) t.freeform_allowed += w.sp.say_coach_cnt_max;
}

// A player's (clang (ver MIN MAX)) goes to his team's online coach (protocol 8 and later).
void Simulation::sendClangVersions(ClientId coach, const Player& p) {
    send(coach, "(clang (ver (p \"" + world_.team(p.side).name + "\" " + std::to_string(p.unum) + ") " +
                    std::to_string(p.clang_min) + " " + std::to_string(p.clang_max) + "))");
}

void Simulation::playerClangChanged(const Player& p) {
    for (const auto& [cid, c] : clients_)
        if (c.kind == ClientKind::OnlineCoach && c.side == p.side && c.version >= 8.0) sendClangVersions(cid, p);
}

}  // namespace fuzzball::server
