// Parser of sense_body; see sense_body.hpp. Entries are read by name, so their order does
// not matter; an unknown entry (a newer server's) is skipped, a malformed one is an error.
#include "core/messages/sense_body.hpp"

#include "core/messages/list_reader.hpp"

namespace fuzzball::core::msg {

namespace {

// Bits of the entries every v15+ sense_body carries.
enum Required : unsigned {
    kViewMode = 1u << 0, kStamina = 1u << 1, kSpeed = 1u << 2, kHeadAngle = 1u << 3,
    kKick = 1u << 4, kDash = 1u << 5, kTurn = 1u << 6, kSay = 1u << 7, kTurnNeck = 1u << 8,
    kCatch = 1u << 9, kMove = 1u << 10, kChangeView = 1u << 11, kArm = 1u << 12,
    kFocus = 1u << 13, kTackle = 1u << 14, kCollision = 1u << 15, kFoul = 1u << 16,
    kAllRequired = (1u << 17) - 1
};

Result<int> singleInt(const Sexp& entry) {
    ListReader r(entry, "sense_body");
    r.skip();
    FUZZBALL_TRY(v, r.integer(entry.head()));
    FUZZBALL_CHECK(r.finish());
    return v;
}

Result<bool> readFocus(const Sexp& entry, SenseBodyMessage& m) {
    ListReader r(entry, "sense_body focus");
    r.skip();
    FUZZBALL_TRY(target, r.sublist("target"));
    const Sexp at = target.peek();
    FUZZBALL_TRY(who, target.atom("focus target"));
    if (who != "none") {
        const auto side = sideFromText(who);
        if (!side) return target.error(at, "expected none, l or r, got");
        m.focus_side = side;
        FUZZBALL_TRY_ASSIGN(m.focus_unum, target.integer("focus uniform number"));
    }
    FUZZBALL_CHECK(target.finish());
    FUZZBALL_TRY_ASSIGN(m.focus_count, r.intEntry("count"));
    return r.finish();
}

Result<bool> readCollision(const Sexp& entry, SenseBodyMessage& m) {
    ListReader r(entry, "sense_body collision");
    r.skip();
    if (r.accept("none")) return r.finish();
    if (r.atEnd()) return r.missing("collision kind");
    while (!r.atEnd()) {
        const Sexp c = r.next();
        const std::string_view what = c.isList() && c.size() == 1 ? c.head() : std::string_view();
        if (what == "ball") {
            m.collision_ball = true;
        } else if (what == "player") {
            m.collision_player = true;
        } else if (what == "post") {
            m.collision_post = true;
        } else {
            return r.error(c, "unknown collision");
        }
    }
    return true;
}

Result<bool> readFoul(const Sexp& entry, SenseBodyMessage& m) {
    ListReader r(entry, "sense_body foul");
    r.skip();
    FUZZBALL_TRY_ASSIGN(m.foul_charged_cycles, r.intEntry("charged"));
    FUZZBALL_TRY(card, r.sublist("card"));
    const Sexp at = card.peek();
    FUZZBALL_TRY(which, card.atom("card"));
    if (which == "none") {
        m.card = Card::None;
    } else if (which == "yellow") {
        m.card = Card::Yellow;
    } else if (which == "red") {
        m.card = Card::Red;
    } else {
        return card.error(at, "unknown card");
    }
    FUZZBALL_CHECK(card.finish());
    return r.finish();
}

Result<bool> readEntry(const Sexp& e, SenseBodyMessage& m, unsigned& seen) {
    const std::string_view h = e.head();
    ListReader r(e, "sense_body");
    r.skip();
    auto counter = [&](int& field, unsigned bit) -> Result<bool> {
        FUZZBALL_TRY_ASSIGN(field, singleInt(e));
        seen |= bit;
        return true;
    };
    switch (h.empty() ? '\0' : h[0]) {
        case 'a':
            if (h == "arm") {
                FUZZBALL_TRY_ASSIGN(m.arm, parseArm(e, "sense_body arm"));
                seen |= kArm;
                return true;
            }
            break;
        case 'c':
            if (h == "catch") return counter(m.catch_count, kCatch);
            if (h == "change_view") return counter(m.change_view_count, kChangeView);
            if (h == "change_focus") {
                FUZZBALL_TRY_ASSIGN(m.change_focus_count, singleInt(e));
                return true;
            }
            if (h == "collision") {
                seen |= kCollision;
                return readCollision(e, m);
            }
            break;
        case 'd':
            if (h == "dash") return counter(m.dash_count, kDash);
            break;
        case 'f':
            if (h == "focus") {
                seen |= kFocus;
                return readFocus(e, m);
            }
            if (h == "foul") {
                seen |= kFoul;
                return readFoul(e, m);
            }
            if (h == "focus_point") {
                FUZZBALL_TRY_ASSIGN(m.focus_point_dist_m, r.number("focus point distance"));
                FUZZBALL_TRY_ASSIGN(m.focus_point_dir_deg, r.number("focus point direction"));
                return r.finish();
            }
            break;
        case 'h':
            if (h == "head_angle") {
                FUZZBALL_TRY_ASSIGN(m.head_angle_deg, r.number("head angle"));
                seen |= kHeadAngle;
                return r.finish();
            }
            break;
        case 'k':
            if (h == "kick") return counter(m.kick_count, kKick);
            break;
        case 'm':
            if (h == "move") return counter(m.move_count, kMove);
            break;
        case 's':
            if (h == "say") return counter(m.say_count, kSay);
            if (h == "stamina") {
                FUZZBALL_TRY_ASSIGN(m.stamina, r.number("stamina"));
                FUZZBALL_TRY_ASSIGN(m.effort, r.number("effort"));
                if (!r.atEnd()) FUZZBALL_TRY_ASSIGN(m.capacity, r.number("capacity"));
                seen |= kStamina;
                return r.finish();
            }
            if (h == "speed") {
                FUZZBALL_TRY_ASSIGN(m.speed_m_per_cycle, r.number("speed amount"));
                FUZZBALL_TRY_ASSIGN(m.speed_dir_deg, r.number("speed direction"));
                seen |= kSpeed;
                return r.finish();
            }
            break;
        case 't':
            if (h == "turn") return counter(m.turn_count, kTurn);
            if (h == "turn_neck") return counter(m.turn_neck_count, kTurnNeck);
            if (h == "tackle") {
                FUZZBALL_TRY_ASSIGN(m.tackle_expires_cycles, r.intEntry("expires"));
                FUZZBALL_TRY_ASSIGN(m.tackle_count, r.intEntry("count"));
                seen |= kTackle;
                return r.finish();
            }
            break;
        case 'v':
            if (h == "view_mode") {
                const Sexp qa = r.peek();
                FUZZBALL_TRY(q, r.atom("view quality"));
                const auto quality = viewQualityFromText(q);
                if (!quality) return r.error(qa, "unknown view quality");
                const Sexp wa = r.peek();
                FUZZBALL_TRY(w, r.atom("view width"));
                const auto width = viewWidthFromText(w);
                if (!width) return r.error(wa, "unknown view width");
                m.view_quality = *quality;
                m.view_width = *width;
                seen |= kViewMode;
                return r.finish();
            }
            break;
        default: break;
    }
    return true;  // a newer server's entry
}

}  // namespace

Result<SenseBodyMessage> parseSenseBody(const Sexp& message) {
    ListReader r(message, "sense_body");
    FUZZBALL_CHECK(r.keyword("sense_body"));
    SenseBodyMessage m;
    FUZZBALL_TRY_ASSIGN(m.time, r.integer("time"));
    unsigned seen = 0;
    while (!r.atEnd()) {
        const Sexp e = r.next();
        if (!e.isList() || e.head().empty()) return r.error(e, "expected (NAME ...), got");
        FUZZBALL_CHECK(readEntry(e, m, seen));
    }
    if ((seen & kAllRequired) != kAllRequired) {
        static constexpr const char* kNames[] = {
            "view_mode", "stamina", "speed", "head_angle", "kick", "dash", "turn", "say",
            "turn_neck", "catch", "move", "change_view", "arm", "focus", "tackle", "collision",
            "foul"};
        for (unsigned i = 0; i < 17; ++i) {
            if (!(seen & (1u << i))) return r.missing(std::string("(") + kNames[i] + " ...)");
        }
    }
    return m;
}

}  // namespace fuzzball::core::msg
