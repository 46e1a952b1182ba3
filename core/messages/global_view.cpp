// Parsers of see_global and (ok look ...); see global_view.hpp.
#include "core/messages/global_view.hpp"

#include "core/messages/list_reader.hpp"

namespace fuzzball::core::msg {

namespace {

Result<bool> readPlayer(const Sexp& obj, GlobalPlayer& p) {
    ListReader r(obj, "global player");
    ListReader name(r.next(), "global player name");
    FUZZBALL_CHECK(name.keyword("p"));
    FUZZBALL_TRY(team, name.string("team name"));
    p.team = std::string(team);
    const Sexp ua = name.peek();
    FUZZBALL_TRY_ASSIGN(p.unum, name.integer("uniform number"));
    if (p.unum < 1 || p.unum > 11) return name.error(ua, "uniform number out of range:");
    if (name.accept("goalie")) p.goalie = true;
    FUZZBALL_CHECK(name.finish());
    FUZZBALL_TRY_ASSIGN(p.x_m, r.number("x"));
    FUZZBALL_TRY_ASSIGN(p.y_m, r.number("y"));
    FUZZBALL_TRY_ASSIGN(p.vx_m_per_cycle, r.number("vx"));
    FUZZBALL_TRY_ASSIGN(p.vy_m_per_cycle, r.number("vy"));
    FUZZBALL_TRY_ASSIGN(p.body_deg, r.number("body"));
    FUZZBALL_TRY_ASSIGN(p.neck_deg, r.number("neck"));
    if (r.nextIsNumber()) FUZZBALL_TRY_ASSIGN(p.point_dir_deg, r.number("pointing direction"));
    readPlayerStateFlags(r, p);
    return r.finish();
}

Result<bool> readObjects(ListReader& r, GlobalView& v) {
    FUZZBALL_TRY_ASSIGN(v.time, r.integer("time"));
    while (!r.atEnd()) {
        const Sexp obj = r.next();
        const Sexp name = obj.isList() ? obj[0] : Sexp();
        const std::string_view kind = name.isList() ? name.head() : std::string_view();
        if (kind == "g" && name.size() == 2) {
            const auto side = sideFromText(name[1].isAtom() ? name[1].text() : "");
            if (!side) return r.error(name, "unknown goal");
            ListReader g(obj, "global goal");
            g.skip();
            GlobalGoal goal;
            goal.side = *side;
            FUZZBALL_TRY_ASSIGN(goal.x_m, g.number("goal x"));
            FUZZBALL_TRY_ASSIGN(goal.y_m, g.number("goal y"));
            FUZZBALL_CHECK(g.finish());
            v.goals.push_back(goal);
        } else if (kind == "b" && name.size() == 1) {
            if (v.ball) return r.error(obj, "second ball:");
            ListReader b(obj, "global ball");
            b.skip();
            GlobalBall ball;
            FUZZBALL_TRY_ASSIGN(ball.x_m, b.number("ball x"));
            FUZZBALL_TRY_ASSIGN(ball.y_m, b.number("ball y"));
            FUZZBALL_TRY_ASSIGN(ball.vx_m_per_cycle, b.number("ball vx"));
            FUZZBALL_TRY_ASSIGN(ball.vy_m_per_cycle, b.number("ball vy"));
            FUZZBALL_CHECK(b.finish());
            v.ball = ball;
        } else if (kind == "p") {
            GlobalPlayer p;
            FUZZBALL_CHECK(readPlayer(obj, p));
            v.players.push_back(std::move(p));
        } else {
            return r.error(obj, "unknown object");
        }
    }
    return true;
}

}  // namespace

Result<SeeGlobalMessage> parseSeeGlobal(const Sexp& message) {
    ListReader r(message, "see_global");
    FUZZBALL_CHECK(r.keyword("see_global"));
    SeeGlobalMessage m;
    m.view.players.reserve(22);
    FUZZBALL_CHECK(readObjects(r, m.view));
    return m;
}

Result<LookReply> parseLookReply(const Sexp& message) {
    ListReader r(message, "ok look");
    FUZZBALL_CHECK(r.keyword("ok"));
    FUZZBALL_CHECK(r.keyword("look"));
    LookReply m;
    m.view.players.reserve(22);
    FUZZBALL_CHECK(readObjects(r, m.view));
    return m;
}

}  // namespace fuzzball::core::msg
