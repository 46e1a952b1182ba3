// The command queue of one cycle: behaviours and skills put commands here, the client sends
// them as one datagram. It enforces the server's per-cycle rules on our side (reference 3.2):
// one body command (the first one wins, as on the server), one turn_neck, one change_view.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/commands/player_command.hpp"
#include "skills/commands.hpp"

namespace fuzzball::agent {

class ActionEffector {
public:
    // dash, turn, kick, catch, move, tackle (and the leg dash); false if one is queued.
    bool setBody(const core::PlayerCommand& c);
    bool hasBody() const { return body_.has_value(); }
    const std::optional<core::PlayerCommand>& body() const { return body_; }
    void setNeck(const core::cmd::TurnNeck& n);
    bool hasNeck() const { return neck_.has_value(); }
    const std::optional<core::cmd::TurnNeck>& neck() const { return neck_; }
    void setView(const core::cmd::ChangeView& v) { view_ = v; }
    bool hasView() const { return view_.has_value(); }
    // One say a cycle (the server's rule): a later one replaces the earlier.
    void say(const std::string& text);
    std::optional<std::string> said() const;  // this cycle's say, if any
    // Any command, put in the right slot (body kinds through setBody).
    void add(const core::PlayerCommand& c);
    // A command outside the player's set (the online coach's change_player_type) sent in a
    // datagram of its own, before the others: rcssserver reads one command per coach datagram.
    void addAlone(std::string text) { alone_.push_back(std::move(text)); }
    const std::vector<std::string>& aloneDatagrams() const { return alone_; }

    bool empty() const;  // no player command (addAlone's texts aside)
    // Body first, then neck, view and the rest, in the order they were added.
    std::vector<core::PlayerCommand> commands() const;
    std::string datagram() const;
    void clear();

    // True for the command kinds that take the body slot.
    static bool isBodyCommand(const core::PlayerCommand& c);

private:
    std::optional<core::PlayerCommand> body_;
    std::optional<core::cmd::TurnNeck> neck_;
    std::optional<core::cmd::ChangeView> view_;
    std::vector<core::PlayerCommand> other_;
    std::vector<std::string> alone_;
};

}  // namespace fuzzball::agent
