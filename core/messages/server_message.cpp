// The dispatcher: picks the parser by the message's head; see server_message.hpp.
#include "core/messages/server_message.hpp"

#include <exception>
#include <string>

namespace fuzzball::core {

namespace {

template <class T>
Result<ServerMessage> lift(Result<T> r) {
    if (!r) return r.error();
    return ServerMessage(std::move(*r));
}

template <class T, class P>
Result<ServerMessage> liftParams(Result<P> r) {
    if (!r) return r.error();
    return ServerMessage(T{std::move(*r)});
}

Result<ServerMessage> dispatch(const Sexp& m) {
    if (!m.isList()) return makeError("expected a message list", m.offset());
    const std::string_view head = m.head();
    if (head.empty()) return makeError("message without a name", m.offset());
    switch (head[0]) {
        case 'c':
            if (head == "change_player_type") return lift(msg::parseChangePlayerType(m));
            break;
        case 'e':
            if (head == "error") return lift(msg::parseErrorReply(m));
            break;
        case 'f':
            if (head == "fullstate") return lift(msg::parseFullState(m));
            break;
        case 'h':
            if (head == "hear") return lift(msg::parseHear(m));
            break;
        case 'i':
            if (head == "init") return lift(msg::parseInitReply(m));
            break;
        case 'o':
            if (head == "ok") {
                const Sexp what = m[1];
                if (what.is("look")) return lift(msg::parseLookReply(m));
                if (what.is("team_names")) return lift(msg::parseTeamNamesReply(m));
                return lift(msg::parseOkReply(m));
            }
            break;
        case 'p':
            if (head == "player_param") {
                return liftParams<msg::PlayerParamMessage>(parsePlayerParams(m));
            }
            if (head == "player_type") return liftParams<msg::PlayerTypeMessage>(parsePlayerType(m));
            break;
        case 'r':
            if (head == "reconnect") return lift(msg::parseReconnectReply(m));
            break;
        case 's':
            if (head == "see") return lift(msg::parseSee(m));
            if (head == "sense_body") return lift(msg::parseSenseBody(m));
            if (head == "see_global") return lift(msg::parseSeeGlobal(m));
            if (head == "score") return lift(msg::parseScore(m));
            if (head == "server_param") {
                return liftParams<msg::ServerParamMessage>(parseServerParams(m));
            }
            break;
        case 't':
            if (head == "think") return lift(msg::parseThink(m));
            break;
        case 'w':
            if (head == "warning") return lift(msg::parseWarningReply(m));
            break;
        default: break;
    }
    return makeError("unknown message '" + std::string(head.substr(0, 40)) + "'", m.offset());
}

}  // namespace

Result<ServerMessage> parseServerMessage(const Sexp& message) {
    try {
        return dispatch(message);
    } catch (const std::exception& e) {  // only allocation failure can get here
        return makeError(std::string("internal error: ") + e.what(), message.offset());
    }
}

Result<ServerMessage> parseServerMessage(std::string_view datagram) {
    try {
        auto doc = SexpDocument::parse(datagram);
        if (!doc) return doc.error();
        const auto& roots = doc->roots();
        if (roots.empty()) return makeError("empty message", 0);
        if (roots.size() > 1) return makeError("more than one message in a datagram", roots[1].offset());
        return dispatch(roots[0]);
    } catch (const std::exception& e) {
        return makeError(std::string("internal error: ") + e.what(), 0);
    }
}

std::string_view messageTypeName(const ServerMessage& m) {
    static constexpr std::string_view kNames[] = {
        "init",      "reconnect",    "error",        "warning",    "ok",
        "ok team_names", "ok look",  "server_param", "player_param", "player_type",
        "see",       "sense_body",   "hear",         "fullstate",  "see_global",
        "change_player_type", "score", "think"};
    static_assert(std::size(kNames) == std::variant_size_v<ServerMessage>);
    return kNames[m.index()];
}

}  // namespace fuzzball::core
