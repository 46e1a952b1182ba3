// The short server messages: init / reconnect replies, error / warning / ok replies,
// change_player_type, score and think (reference sections 1.2, 1.7, 1.9, 2.10 and 9).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/messages/common.hpp"
#include "core/messages/list_reader.hpp"
#include "core/play_mode.hpp"
#include "core/result.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core::msg {

// `(init SIDE UNUM PLAYMODE)` (player), `(init ok)` (trainer), `(init SIDE ok)` (online coach).
struct InitReply {
    enum class Client { Player, Trainer, OnlineCoach };
    Client client = Client::Player;
    std::optional<Side> side;  // player and online coach
    int unum = 0;              // player only
    PlayMode play_mode = PlayMode::Null;  // player only
};

// `(reconnect SIDE PLAYMODE)`.
struct ReconnectReply {
    Side side = Side::Left;
    PlayMode play_mode = PlayMode::Null;
};

// `(error REASON...)`, e.g. `illegal_command_form`, `no team with name X` (words joined by
// one space).
struct ErrorReply {
    std::string reason;
};

// `(warning REASON...)`, e.g. `message_not_null_terminated`.
struct WarningReply {
    std::string reason;
};

// Any `(ok COMMAND ARG...)` other than look and team_names: `(ok synch_see)`,
// `(ok move)`, `(ok eye on)`, `(ok change_player_type TeamL 2 3)`, `(ok clang (ver 7 8))`.
// Each argument is its raw source text (a list argument keeps its parentheses).
struct OkReply {
    std::string command;
    std::vector<std::string> args;
};

// `(ok team_names [(team l NAME)] [(team r NAME)])`: empty for a side without a team.
struct TeamNamesReply {
    std::string left;
    std::string right;
};

// `(change_player_type UNUM TYPE)` (teammate), `(change_player_type UNUM)` (opponent),
// `(change_player_type SIDE UNUM goalie)` (a player was made goalie, v16+).
struct ChangePlayerTypeMessage {
    int unum = 0;
    std::optional<int> type;  // teammates only
    std::optional<Side> side;  // goalie form only
    bool goalie = false;
};

// `(score TIME OUR THEIR)`, from the receiver's point of view.
struct ScoreMessage {
    int time = 0;
    int our = 0;
    int their = 0;
};

// `(think)`: synch mode, the server waits for `(done)`.
struct ThinkMessage {};

Result<InitReply> parseInitReply(const Sexp& message);
Result<ReconnectReply> parseReconnectReply(const Sexp& message);
Result<ErrorReply> parseErrorReply(const Sexp& message);
Result<WarningReply> parseWarningReply(const Sexp& message);
Result<OkReply> parseOkReply(const Sexp& message);
Result<TeamNamesReply> parseTeamNamesReply(const Sexp& message);
Result<ChangePlayerTypeMessage> parseChangePlayerType(const Sexp& message);
Result<ScoreMessage> parseScore(const Sexp& message);
Result<ThinkMessage> parseThink(const Sexp& message);

// Joins the source text of the remaining elements with single spaces.
std::string joinRest(ListReader& r);

}  // namespace fuzzball::core::msg
