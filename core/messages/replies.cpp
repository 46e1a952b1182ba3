// Parsers of the short server replies; see replies.hpp.
#include "core/messages/replies.hpp"

#include "core/messages/list_reader.hpp"

namespace fuzzball::core::msg {

namespace {

Result<Side> readSide(ListReader& r) {
    const Sexp s = r.peek();
    FUZZBALL_TRY(t, r.atom("side"));
    if (auto side = sideFromText(t)) return *side;
    return r.error(s, "expected side l or r, got");
}

Result<PlayMode> readPlayMode(ListReader& r) {
    const Sexp s = r.peek();
    FUZZBALL_TRY(t, r.atom("play mode"));
    if (auto m = playModeFromName(t)) return *m;
    return r.error(s, "unknown play mode");
}

Result<int> readUnum(ListReader& r) {
    const Sexp s = r.peek();
    FUZZBALL_TRY(u, r.integer("uniform number"));
    if (u < 1 || u > 11) return r.error(s, "uniform number out of range 1..11:");
    return u;
}

}  // namespace

std::string joinRest(ListReader& r) {
    std::string out;
    while (!r.atEnd()) {
        if (!out.empty()) out += ' ';
        out += r.next().source();
    }
    return out;
}

Result<InitReply> parseInitReply(const Sexp& message) {
    ListReader r(message, "init");
    FUZZBALL_CHECK(r.keyword("init"));
    InitReply reply;
    if (r.accept("ok")) {
        reply.client = InitReply::Client::Trainer;
    } else {
        FUZZBALL_TRY_ASSIGN(reply.side, readSide(r));
        if (r.accept("ok")) {
            reply.client = InitReply::Client::OnlineCoach;
        } else {
            FUZZBALL_TRY_ASSIGN(reply.unum, readUnum(r));
            FUZZBALL_TRY_ASSIGN(reply.play_mode, readPlayMode(r));
        }
    }
    FUZZBALL_CHECK(r.finish());
    return reply;
}

Result<ReconnectReply> parseReconnectReply(const Sexp& message) {
    ListReader r(message, "reconnect");
    FUZZBALL_CHECK(r.keyword("reconnect"));
    ReconnectReply reply;
    FUZZBALL_TRY_ASSIGN(reply.side, readSide(r));
    FUZZBALL_TRY_ASSIGN(reply.play_mode, readPlayMode(r));
    FUZZBALL_CHECK(r.finish());
    return reply;
}

Result<ErrorReply> parseErrorReply(const Sexp& message) {
    ListReader r(message, "error");
    FUZZBALL_CHECK(r.keyword("error"));
    if (r.atEnd()) return r.missing("reason");
    return ErrorReply{joinRest(r)};
}

Result<WarningReply> parseWarningReply(const Sexp& message) {
    ListReader r(message, "warning");
    FUZZBALL_CHECK(r.keyword("warning"));
    if (r.atEnd()) return r.missing("reason");
    return WarningReply{joinRest(r)};
}

Result<OkReply> parseOkReply(const Sexp& message) {
    ListReader r(message, "ok");
    FUZZBALL_CHECK(r.keyword("ok"));
    OkReply reply;
    FUZZBALL_TRY(command, r.atom("command"));
    reply.command = std::string(command);
    while (!r.atEnd()) reply.args.emplace_back(r.next().source());
    return reply;
}

Result<TeamNamesReply> parseTeamNamesReply(const Sexp& message) {
    ListReader r(message, "ok team_names");
    FUZZBALL_CHECK(r.keyword("ok"));
    FUZZBALL_CHECK(r.keyword("team_names"));
    TeamNamesReply reply;
    while (!r.atEnd()) {
        FUZZBALL_TRY(team, r.sublist("team"));
        FUZZBALL_TRY(side, readSide(team));
        FUZZBALL_TRY(name, team.atom("team name"));
        FUZZBALL_CHECK(team.finish());
        (side == Side::Left ? reply.left : reply.right) = std::string(name);
    }
    return reply;
}

Result<ChangePlayerTypeMessage> parseChangePlayerType(const Sexp& message) {
    ListReader r(message, "change_player_type");
    FUZZBALL_CHECK(r.keyword("change_player_type"));
    ChangePlayerTypeMessage m;
    if (!r.nextIsNumber()) {  // (change_player_type SIDE UNUM goalie)
        FUZZBALL_TRY_ASSIGN(m.side, readSide(r));
        FUZZBALL_TRY_ASSIGN(m.unum, readUnum(r));
        FUZZBALL_CHECK(r.keyword("goalie"));
        m.goalie = true;
    } else {
        FUZZBALL_TRY_ASSIGN(m.unum, readUnum(r));
        if (!r.atEnd()) {
            const Sexp at = r.peek();
            FUZZBALL_TRY(type, r.integer("player type"));
            if (type < 0) return r.error(at, "negative player type");
            m.type = type;
        }
    }
    FUZZBALL_CHECK(r.finish());
    return m;
}

Result<ScoreMessage> parseScore(const Sexp& message) {
    ListReader r(message, "score");
    FUZZBALL_CHECK(r.keyword("score"));
    ScoreMessage m;
    FUZZBALL_TRY_ASSIGN(m.time, r.integer("time"));
    FUZZBALL_TRY_ASSIGN(m.our, r.integer("our score"));
    FUZZBALL_TRY_ASSIGN(m.their, r.integer("their score"));
    FUZZBALL_CHECK(r.finish());
    return m;
}

Result<ThinkMessage> parseThink(const Sexp& message) {
    ListReader r(message, "think");
    FUZZBALL_CHECK(r.keyword("think"));
    FUZZBALL_CHECK(r.finish());
    return ThinkMessage{};
}

}  // namespace fuzzball::core::msg
