// Trainer (offline coach) commands of rcssserver 19 (reference section 9): types, parser
// and builders.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/result.hpp"

namespace fuzzball::core {

namespace trainer {

struct Init { double version = 3.0; };
struct Start {};
struct ChangeMode { std::string mode; };
struct MoveBall {
    double x = 0.0, y = 0.0;
    std::optional<double> dir;              // ignored by the server
    std::optional<double> vx, vy;           // both or none
};
struct MovePlayer {
    std::string team;
    int unum = 0;
    double x = 0.0, y = 0.0;
    std::optional<double> dir;              // degrees
    std::optional<double> vx, vy;
};
struct Look {};
struct TeamNames {};
struct Recover {};
struct CheckBall {};
struct Say { std::string message; };
struct Ear { bool on = true; };
struct Eye { bool on = true; };
struct ChangePlayerType {
    std::string team;
    int unum = 0;
    int type = 0;
};
struct Done {};

}  // namespace trainer

using TrainerCommand =
    std::variant<trainer::Init, trainer::Start, trainer::ChangeMode, trainer::MoveBall,
                 trainer::MovePlayer, trainer::Look, trainer::TeamNames, trainer::Recover,
                 trainer::CheckBall, trainer::Say, trainer::Ear, trainer::Eye,
                 trainer::ChangePlayerType, trainer::Done>;

struct TrainerParseError {
    bool unknown_command = false;  // (error unknown_command) rather than illegal_command_form
    Error error;
};

struct ParsedTrainerCommands {
    std::vector<TrainerCommand> commands;
    std::optional<TrainerParseError> error;
};

ParsedTrainerCommands parseTrainerCommands(std::string_view datagram);
std::string toString(const TrainerCommand& c);

}  // namespace fuzzball::core
