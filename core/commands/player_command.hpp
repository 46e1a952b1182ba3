// Player commands of protocol 19 (reference section 3.1) as plain value types, the parser
// that turns a datagram into them and the builders (toString) clients use to send them.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/result.hpp"

namespace fuzzball::core {

namespace cmd {

struct Dash {  // (dash POWER [DIR])
    double power = 0.0;
    std::optional<double> dir;
};
struct Leg {
    double power = 0.0;
    double dir = 0.0;
};
struct LegDash {  // (dash (l P D) [(r P D)]) in either order
    std::optional<Leg> left;
    std::optional<Leg> right;
    bool left_first = true;  // only for printing back in the received order
};
struct Turn { double moment = 0.0; };
struct TurnNeck { double moment = 0.0; };
struct Kick { double power = 0.0; double dir = 0.0; };
struct LongKick { double power = 0.0; double dir = 0.0; };
struct Catch { double dir = 0.0; };
struct Move { double x = 0.0; double y = 0.0; };
struct Tackle {
    double power_or_dir = 0.0;
    std::optional<bool> foul;  // on/true -> true, off/false -> false
};
struct Say {
    std::string message;
    bool quoted = true;
};
enum class ViewWidth { Narrow, Normal, Wide };
enum class ViewQuality { High, Low };
struct ChangeView {
    ViewWidth width = ViewWidth::Normal;
    std::optional<ViewQuality> quality;
};
struct ChangeFocus { double dist = 0.0; double dir = 0.0; };
struct PointTo {
    bool off = false;
    double dist = 0.0;
    double dir = 0.0;
};
struct AttentionTo {
    bool off = false;
    std::string team;  // our | opp | l | r | left | right | a team name
    int unum = 0;
};
struct SenseBody {};
struct Score {};
struct Bye {};
struct Done {};
struct SynchSee {};
struct GaussianSee {};
struct Compression { int level = 0; };
struct Clang { int min = 0; int max = 0; };
struct Ear {
    bool on = true;
    std::string team;                 // empty: both teams
    std::optional<bool> partial;      // partial|p -> true, complete|c -> false, none: both
};

}  // namespace cmd

using PlayerCommand =
    std::variant<cmd::Dash, cmd::LegDash, cmd::Turn, cmd::TurnNeck, cmd::Kick, cmd::LongKick,
                 cmd::Catch, cmd::Move, cmd::Tackle, cmd::Say, cmd::ChangeView,
                 cmd::ChangeFocus, cmd::PointTo, cmd::AttentionTo, cmd::SenseBody, cmd::Score,
                 cmd::Bye, cmd::Done, cmd::SynchSee, cmd::GaussianSee, cmd::Compression,
                 cmd::Clang, cmd::Ear>;

// Everything parsed before the first malformed command, and that error (offset into the
// datagram). rcssserver executes the commands before a bad one, then answers
// (error illegal_command_form).
struct ParsedCommands {
    std::vector<PlayerCommand> commands;
    std::optional<Error> error;
};

ParsedCommands parsePlayerCommands(std::string_view datagram);

// The command as a client sends it, e.g. "(dash 100 30)"; parse(toString(c)) == c.
std::string toString(const PlayerCommand& c);

std::string_view viewWidthName(cmd::ViewWidth w);

}  // namespace fuzzball::core
