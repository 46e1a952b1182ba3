// Every server-to-client message of protocol 19 (15-18 where they differ) as one variant,
// and the dispatcher that parses a datagram into it. parseServerMessage never throws:
// malformed input gives an Error with the byte offset of the offending element.
#pragma once

#include <string_view>
#include <variant>

#include "core/messages/fullstate.hpp"
#include "core/messages/global_view.hpp"
#include "core/messages/hear.hpp"
#include "core/messages/replies.hpp"
#include "core/messages/see.hpp"
#include "core/messages/sense_body.hpp"
#include "core/params.hpp"
#include "core/result.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core {

namespace msg {

struct ServerParamMessage {
    ServerParams params;
};
struct PlayerParamMessage {
    PlayerParams params;
};
struct PlayerTypeMessage {
    PlayerType type;
};

}  // namespace msg

using ServerMessage =
    std::variant<msg::InitReply, msg::ReconnectReply, msg::ErrorReply, msg::WarningReply,
                 msg::OkReply, msg::TeamNamesReply, msg::LookReply, msg::ServerParamMessage,
                 msg::PlayerParamMessage, msg::PlayerTypeMessage, msg::SeeMessage,
                 msg::SenseBodyMessage, msg::HearMessage, msg::FullStateMessage,
                 msg::SeeGlobalMessage, msg::ChangePlayerTypeMessage, msg::ScoreMessage,
                 msg::ThinkMessage>;

// Parses one datagram (up to a NUL byte) holding exactly one message.
Result<ServerMessage> parseServerMessage(std::string_view datagram);
// Parses one already-read top-level expression.
Result<ServerMessage> parseServerMessage(const Sexp& message);

// A short name of the message's type: "see", "sense_body", "ok look", "init", ...
std::string_view messageTypeName(const ServerMessage& m);

}  // namespace fuzzball::core
