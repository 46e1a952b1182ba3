// Parser of fullstate; see fullstate.hpp.
#include "core/messages/fullstate.hpp"

#include "core/messages/list_reader.hpp"

namespace fuzzball::core::msg {

namespace {

Result<bool> readPlayMode(ListReader& r, FullStateMessage& m) {
    FUZZBALL_TRY(pm, r.sublist("pmode"));
    const Sexp at = pm.peek();
    FUZZBALL_TRY(name, pm.atom("play mode"));
    if (name == "goalie_catch_ball_l" || name == "goalie_catch_ball_r") {
        m.goalie_catch_ball = true;
        m.play_mode = name.back() == 'l' ? PlayMode::FreeKick_L : PlayMode::FreeKick_R;
    } else if (auto mode = playModeFromName(name)) {
        m.play_mode = *mode;
    } else {
        return pm.error(at, "unknown play mode");
    }
    return pm.finish();
}

Result<bool> readViewMode(ListReader& r, FullStateMessage& m) {
    FUZZBALL_TRY(vm, r.sublist("vmode"));
    const Sexp qa = vm.peek();
    FUZZBALL_TRY(q, vm.atom("view quality"));
    const auto quality = viewQualityFromText(q);
    if (!quality) return vm.error(qa, "unknown view quality");
    const Sexp wa = vm.peek();
    FUZZBALL_TRY(w, vm.atom("view width"));
    const auto width = viewWidthFromText(w);
    if (!width) return vm.error(wa, "unknown view width");
    m.view_quality = *quality;
    m.view_width = *width;
    return vm.finish();
}

Result<bool> readCounts(ListReader& r, FullStateMessage& m) {
    FUZZBALL_TRY(c, r.sublist("count"));
    FUZZBALL_TRY_ASSIGN(m.kick_count, c.integer("kick count"));
    FUZZBALL_TRY_ASSIGN(m.dash_count, c.integer("dash count"));
    FUZZBALL_TRY_ASSIGN(m.turn_count, c.integer("turn count"));
    FUZZBALL_TRY_ASSIGN(m.catch_count, c.integer("catch count"));
    FUZZBALL_TRY_ASSIGN(m.move_count, c.integer("move count"));
    FUZZBALL_TRY_ASSIGN(m.turn_neck_count, c.integer("turn_neck count"));
    FUZZBALL_TRY_ASSIGN(m.change_view_count, c.integer("change_view count"));
    FUZZBALL_TRY_ASSIGN(m.say_count, c.integer("say count"));
    if (!c.atEnd()) FUZZBALL_TRY_ASSIGN(m.change_focus_count, c.integer("change_focus count"));
    return c.finish();
}

Result<bool> readBall(const Sexp& obj, FullStateBall& b) {
    ListReader r(obj, "fullstate ball");
    r.skip();  // (b)
    FUZZBALL_TRY_ASSIGN(b.x_m, r.number("ball x"));
    FUZZBALL_TRY_ASSIGN(b.y_m, r.number("ball y"));
    FUZZBALL_TRY_ASSIGN(b.vx_m_per_cycle, r.number("ball vx"));
    FUZZBALL_TRY_ASSIGN(b.vy_m_per_cycle, r.number("ball vy"));
    return r.finish();
}

Result<bool> readPlayerName(const Sexp& name, FullStatePlayer& p) {
    ListReader r(name, "fullstate player name");
    FUZZBALL_CHECK(r.keyword("p"));
    const Sexp sa = r.peek();
    FUZZBALL_TRY(side, r.atom("side"));
    const auto s = sideFromText(side);
    if (!s) return r.error(sa, "expected side l or r, got");
    p.side = *s;
    const Sexp ua = r.peek();
    FUZZBALL_TRY_ASSIGN(p.unum, r.integer("uniform number"));
    if (p.unum < 1 || p.unum > 11) return r.error(ua, "uniform number out of range:");
    if (r.accept("g")) p.goalie = true;
    // v8-13 printed either "g" or the type; v14+ prints "g" and the type.
    if (!r.atEnd() || !p.goalie) {
        const Sexp ta = r.peek();
        FUZZBALL_TRY_ASSIGN(p.type, r.integer("player type"));
        if (p.type < 0) return r.error(ta, "negative player type");
    }
    return r.finish();
}

Result<bool> readPlayer(const Sexp& obj, FullStatePlayer& p) {
    ListReader r(obj, "fullstate player");
    FUZZBALL_CHECK(readPlayerName(r.next(), p));
    FUZZBALL_TRY_ASSIGN(p.x_m, r.number("x"));
    FUZZBALL_TRY_ASSIGN(p.y_m, r.number("y"));
    FUZZBALL_TRY_ASSIGN(p.vx_m_per_cycle, r.number("vx"));
    FUZZBALL_TRY_ASSIGN(p.vy_m_per_cycle, r.number("vy"));
    FUZZBALL_TRY_ASSIGN(p.body_deg, r.number("body"));
    FUZZBALL_TRY_ASSIGN(p.neck_deg, r.number("neck"));
    if (r.nextIsNumber()) {
        FUZZBALL_TRY_ASSIGN(p.arm_dist_m, r.number("arm distance"));
        FUZZBALL_TRY_ASSIGN(p.arm_dir_rad, r.number("arm direction"));
    }
    if (r.peek().isList() && r.peek().head() == "focus_point") {
        FUZZBALL_TRY(fp, r.sublist("focus_point"));
        FUZZBALL_TRY_ASSIGN(p.focus_point_dist_m, fp.number("focus point distance"));
        FUZZBALL_TRY_ASSIGN(p.focus_point_dir_deg, fp.number("focus point direction"));
        FUZZBALL_CHECK(fp.finish());
    }
    FUZZBALL_TRY(st, r.sublist("stamina"));
    FUZZBALL_TRY_ASSIGN(p.stamina, st.number("stamina"));
    FUZZBALL_TRY_ASSIGN(p.effort, st.number("effort"));
    FUZZBALL_TRY_ASSIGN(p.recovery, st.number("recovery"));
    if (!st.atEnd()) FUZZBALL_TRY_ASSIGN(p.capacity, st.number("capacity"));
    FUZZBALL_CHECK(st.finish());
    readPlayerStateFlags(r, p);
    return r.finish();
}

}  // namespace

Result<FullStateMessage> parseFullState(const Sexp& message) {
    ListReader r(message, "fullstate");
    FUZZBALL_CHECK(r.keyword("fullstate"));
    FullStateMessage m;
    FUZZBALL_TRY_ASSIGN(m.time, r.integer("time"));
    FUZZBALL_CHECK(readPlayMode(r, m));
    FUZZBALL_CHECK(readViewMode(r, m));
    FUZZBALL_CHECK(readCounts(r, m));
    FUZZBALL_TRY_ASSIGN(m.arm, parseArm(r.next(), "fullstate arm"));
    FUZZBALL_TRY(score, r.sublist("score"));
    FUZZBALL_TRY_ASSIGN(m.score_our, score.integer("our score"));
    FUZZBALL_TRY_ASSIGN(m.score_their, score.integer("their score"));
    FUZZBALL_CHECK(score.finish());
    bool have_ball = false;
    m.players.reserve(22);
    while (!r.atEnd()) {
        const Sexp obj = r.next();
        const Sexp name = obj.isList() ? obj[0] : Sexp();
        const std::string_view kind = name.isList() ? name.head() : std::string_view();
        if (kind == "b" && name.size() == 1 && !have_ball) {
            FUZZBALL_CHECK(readBall(obj, m.ball));
            have_ball = true;
        } else if (kind == "p") {
            FullStatePlayer p;
            FUZZBALL_CHECK(readPlayer(obj, p));
            m.players.push_back(p);
        } else {
            return r.error(obj, "expected ((b) ...) or ((p ...) ...), got");
        }
    }
    if (!have_ball) return r.missing("((b) ...)");
    return m;
}

}  // namespace fuzzball::core::msg

