// Parser of hear messages; see hear.hpp.
#include "core/messages/hear.hpp"

#include <charconv>

#include "core/messages/list_reader.hpp"
#include "core/messages/replies.hpp"

namespace fuzzball::core::msg {

namespace {

bool startsWith(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

// "l"/"r" + optional "_N" after `prefix`: goal_l_1, yellow_card_r_7, foul_l.
bool sideSuffix(std::string_view text, std::string_view prefix, bool with_number,
                RefereeMessage& m) {
    if (!startsWith(text, prefix)) return false;
    std::string_view rest = text.substr(prefix.size());
    if (rest.empty()) return false;
    const auto side = sideFromText(rest.substr(0, 1));
    if (!side) return false;
    rest.remove_prefix(1);
    if (with_number) {
        if (rest.size() < 2 || rest[0] != '_') return false;
        rest.remove_prefix(1);
        int n = 0;
        const auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), n);
        if (ec != std::errc() || ptr != rest.data() + rest.size() || n < 0) return false;
        m.number = n;
    } else if (!rest.empty()) {
        return false;
    }
    m.side = side;
    return true;
}

// The message of an online coach or a protocol <= 6 speaker: a quoted string, a CLANG list,
// or (old protocols) the unquoted rest of the list.
Result<bool> readFreeMessage(ListReader& r, HearMessage& m) {
    if (r.atEnd()) return r.missing("message");
    const Sexp first = r.peek();
    if (first.isString()) {
        m.message = std::string(first.text());
        m.quoted = true;
        r.skip();
        return r.finish();
    }
    if (first.isList()) m.clang = true;
    m.message = joinRest(r);
    return true;
}

}  // namespace

RefereeMessage classifyRefereeMessage(std::string_view text) {
    RefereeMessage m;
    m.text = std::string(text);
    if (auto mode = playModeFromName(text)) {
        m.event = RefereeEvent::PlayMode;
        m.play_mode = mode;
        return m;
    }
    struct Simple {
        std::string_view name;
        RefereeEvent event;
    };
    static constexpr Simple kSimple[] = {
        {"half_time", RefereeEvent::HalfTime},
        {"time_extended", RefereeEvent::TimeExtended},
        {"time_up", RefereeEvent::TimeUp},
        {"time_up_without_a_team", RefereeEvent::TimeUpWithoutATeam},
        {"penalty_draw", RefereeEvent::PenaltyDraw},
    };
    for (const auto& s : kSimple) {
        if (text == s.name) {
            m.event = s.event;
            return m;
        }
    }
    struct Sided {
        std::string_view prefix;
        bool with_number;
        RefereeEvent event;
    };
    static constexpr Sided kSided[] = {
        {"goal_", true, RefereeEvent::Goal},
        {"goalie_catch_ball_", false, RefereeEvent::GoalieCatchBall},
        {"foul_", false, RefereeEvent::Foul},
        {"yellow_card_", true, RefereeEvent::YellowCard},
        {"red_card_", true, RefereeEvent::RedCard},
        {"penalty_onfield_", false, RefereeEvent::PenaltyOnfield},
        {"penalty_foul_", false, RefereeEvent::PenaltyFoul},
        {"penalty_winner_", false, RefereeEvent::PenaltyWinner},
    };
    for (const auto& s : kSided) {
        if (sideSuffix(text, s.prefix, s.with_number, m)) {
            m.event = s.event;
            return m;
        }
    }
    if (startsWith(text, "training")) {
        m.event = RefereeEvent::Training;
        return m;
    }
    m.event = RefereeEvent::Other;
    return m;
}

Result<HearMessage> parseHear(const Sexp& message) {
    ListReader r(message, "hear");
    FUZZBALL_CHECK(r.keyword("hear"));
    HearMessage m;
    if (r.accept("referee")) {  // trainer: (hear referee T MSG)
        m.trainer_form = true;
        m.sender = HearSender::Referee;
        FUZZBALL_TRY_ASSIGN(m.time, r.integer("time"));
        if (r.atEnd()) return r.missing("referee message");
        m.message = joinRest(r);
        m.referee = classifyRefereeMessage(m.message);
        return m;
    }
    FUZZBALL_TRY_ASSIGN(m.time, r.integer("time"));
    const Sexp who = r.peek();
    if (!who.valid()) return r.missing("sender");
    if (who.isList()) {  // trainer: (hear T (p "TEAM" UNUM) "MSG")
        r.skip();
        ListReader p(who, "hear sender");
        FUZZBALL_CHECK(p.keyword("p"));
        FUZZBALL_TRY(team, p.string("team name"));
        m.team = std::string(team);
        FUZZBALL_TRY_ASSIGN(m.unum, p.integer("uniform number"));
        FUZZBALL_CHECK(p.finish());
        m.trainer_form = true;
        m.sender = HearSender::Player;
        FUZZBALL_TRY(text, r.string("message"));
        m.message = std::string(text);
        m.quoted = true;
        FUZZBALL_CHECK(r.finish());
        return m;
    }
    if (!who.isAtom()) return r.error(who, "expected a sender, got");
    const std::string_view name = who.text();
    if (name == "referee") {
        r.skip();
        m.sender = HearSender::Referee;
        if (r.atEnd()) return r.missing("referee message");
        m.message = joinRest(r);
        m.referee = classifyRefereeMessage(m.message);
        return m;
    }
    if (name == "self" || name == "coach" || name == "online_coach_left" ||
        name == "online_coach_right") {
        r.skip();
        m.sender = name == "self"    ? HearSender::Self
                   : name == "coach" ? HearSender::Trainer
                   : name == "online_coach_left" ? HearSender::OnlineCoachLeft
                                                 : HearSender::OnlineCoachRight;
        FUZZBALL_CHECK(readFreeMessage(r, m));
        if (m.clang && (m.sender == HearSender::Self || m.sender == HearSender::Trainer)) {
            return r.error(who, "a list message from");
        }
        return m;
    }
    if (name == "our") {  // partial: (hear T our UNUM)
        r.skip();
        m.sender = HearSender::Teammate;
        m.partial = true;
        FUZZBALL_TRY_ASSIGN(m.unum, r.integer("uniform number"));
        FUZZBALL_CHECK(r.finish());
        return m;
    }
    if (name == "opp") {  // partial: (hear T opp)
        r.skip();
        m.sender = HearSender::Opponent;
        m.partial = true;
        FUZZBALL_CHECK(r.finish());
        return m;
    }
    FUZZBALL_TRY_ASSIGN(m.dir_deg, r.number("direction or sender"));
    if (r.accept("our")) {
        m.sender = HearSender::Teammate;
        FUZZBALL_TRY_ASSIGN(m.unum, r.integer("uniform number"));
        FUZZBALL_TRY(text, r.string("message"));
        m.message = std::string(text);
        m.quoted = true;
        FUZZBALL_CHECK(r.finish());
        return m;
    }
    if (r.peek().is("opp")) {
        const Sexp opp = r.next();
        if (r.peek().isString()) {
            m.sender = HearSender::Opponent;
            m.message = std::string(r.next().text());
            m.quoted = true;
            FUZZBALL_CHECK(r.finish());
            return m;
        }
        // Protocol <= 6: a player said the word "opp" (unquoted).
        m.sender = HearSender::Player;
        m.message = std::string(opp.source());
        if (!r.atEnd()) m.message += ' ' + joinRest(r);
        return m;
    }
    m.sender = HearSender::Player;
    FUZZBALL_CHECK(readFreeMessage(r, m));
    if (m.clang) return r.error(who, "a list message from");
    return m;
}

}  // namespace fuzzball::core::msg
