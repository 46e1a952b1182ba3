// Parser of the player's `see` message; see see.hpp.
#include "core/messages/see.hpp"

#include <array>
#include <cstdint>

#include "core/messages/list_reader.hpp"

namespace fuzzball::core::msg {

namespace {

constexpr size_t kMaxValues = 7;

struct Values {
    std::array<double, kMaxValues> v{};
    size_t n = 0;
};

// The numbers after the object's name; stops at the first non-number (a player's t/k).
Result<Values> readValues(ListReader& r) {
    Values vals;
    for (;;) {
        const Sexp at = r.peek();
        const auto v = r.tryNumber();
        if (!v) break;
        if (vals.n == kMaxValues) return r.error(at, "too many numbers in object:");
        vals.v[vals.n++] = *v;
    }
    return vals;
}

Error badCount(const ListReader& r, const Sexp& object, const char* kind) {
    return r.error(object, std::string("wrong number of values for ") + kind + ":");
}

// Open-addressing table name -> landmark index, built once from core::field::landmarks()
// (immutable afterwards): a see carries ~50 flags, and a linear search per flag costs more
// than the rest of the object.
class LandmarkTable {
public:
    LandmarkTable() {
        slots_.fill(-1);
        for (int i = 0; i < field::kLandmarkCount; ++i) {
            size_t h = hash(names_[i].name) & kMask;
            while (slots_[h] >= 0) h = (h + 1) & kMask;
            slots_[h] = static_cast<int8_t>(i);
        }
    }
    int find(std::string_view name) const {
        for (size_t h = hash(name) & kMask;; h = (h + 1) & kMask) {
            const int i = slots_[h];
            if (i < 0) return -1;
            if (names_[i].name == name) return i;
        }
    }

private:
    static constexpr size_t kMask = 255;
    static size_t hash(std::string_view s) {
        uint32_t h = 2166136261u;  // FNV-1a
        for (char c : s) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
        return h;
    }
    std::array<field::Landmark, field::kLandmarkCount> names_ = field::landmarks();
    std::array<int8_t, kMask + 1> slots_{};
};

// "f t r 10" from (f t r 10), into a fixed buffer: no allocation per flag.
int landmarkFromName(const Sexp& name) {
    char buf[24];
    size_t len = 0;
    for (Sexp part : name) {
        if (!part.isAtom()) return -1;
        const std::string_view t = part.text();
        if (len + t.size() + 1 > sizeof buf) return -1;
        if (len > 0) buf[len++] = ' ';
        for (char c : t) buf[len++] = c;
    }
    static const LandmarkTable table;
    return table.find(std::string_view(buf, len));
}

Result<bool> readPlayerName(const Sexp& name, SeenPlayer& p, const ListReader& outer) {
    ListReader r(name, "see player name");
    r.skip();  // "p"
    if (r.atEnd()) return true;
    FUZZBALL_TRY(team, r.string("team name"));
    p.team = std::string(team);
    if (r.atEnd()) return true;
    const Sexp at = r.peek();
    FUZZBALL_TRY_ASSIGN(p.unum, r.integer("uniform number"));
    if (p.unum < 1 || p.unum > 11) return outer.error(at, "uniform number out of range:");
    if (r.accept("goalie")) p.goalie = true;
    FUZZBALL_CHECK(r.finish());
    return true;
}

Result<bool> readPlayerValues(ListReader& r, const Sexp& object, SeenPlayer& p) {
    FUZZBALL_TRY(vals, readValues(r));
    const auto& v = vals.v;
    switch (vals.n) {
        case 1: p.dir_deg = v[0]; break;
        case 3: p.point_dir_deg = v[2]; [[fallthrough]];
        case 2: p.dist_m = v[0]; p.dir_deg = v[1]; break;
        case 7: p.point_dir_deg = v[6]; [[fallthrough]];
        case 6: p.body_dir_deg = v[4]; p.head_dir_deg = v[5]; [[fallthrough]];
        case 4:
            p.dist_m = v[0];
            p.dir_deg = v[1];
            p.dist_chg_m = v[2];
            p.dir_chg_deg = v[3];
            break;
        default: return badCount(r, object, "a player");
    }
    if (r.accept("t")) {
        p.tackling = true;
    } else if (r.accept("k")) {
        p.kicking = true;
    }
    return r.finish();
}

// Flags, goals and the ball share the forms (DIR), (DIST DIR) and (DIST DIR DCHG DIRCHG).
template <class T>
Result<bool> readMovingValues(ListReader& r, const Sexp& object, T& o, const char* kind) {
    FUZZBALL_TRY(vals, readValues(r));
    const auto& v = vals.v;
    switch (vals.n) {
        case 1: o.dir_deg = v[0]; break;
        case 4: o.dist_chg_m = v[2]; o.dir_chg_deg = v[3]; [[fallthrough]];
        case 2: o.dist_m = v[0]; o.dir_deg = v[1]; break;
        default: return badCount(r, object, kind);
    }
    return r.finish();
}

Result<bool> readObject(const Sexp& object, SeeMessage& see, const ListReader& outer) {
    if (!object.isList()) return outer.error(object, "expected an object list, got");
    ListReader r(object, "see object");
    const Sexp name = r.next();
    if (!name.isList() || name.empty() || !name[0].isAtom()) {
        return r.error(name.valid() ? name : object, "expected an object name, got");
    }
    const std::string_view kind = name.head();
    const size_t name_size = name.size();
    if (kind == "f" || kind == "g") {
        SeenLandmark l;
        l.index = landmarkFromName(name);
        if (l.index < 0) return r.error(name, "unknown landmark");
        FUZZBALL_CHECK(readMovingValues(r, object, l, "a landmark"));
        see.landmarks.push_back(l);
        return true;
    }
    if (kind == "p" || kind == "P") {
        SeenPlayer p;
        if (kind == "P") {
            if (name_size != 1) return r.error(name, "malformed (P)");
            p.close = true;
        } else {
            FUZZBALL_CHECK(readPlayerName(name, p, r));
        }
        FUZZBALL_CHECK(readPlayerValues(r, object, p));
        see.players.push_back(std::move(p));
        return true;
    }
    if (name_size != 1 && kind != "l") return r.error(name, "unknown object");
    if (kind == "b" || kind == "B") {
        if (see.ball) return r.error(object, "second ball in one see:");
        SeenBall b;
        b.close = kind == "B";
        FUZZBALL_CHECK(readMovingValues(r, object, b, "the ball"));
        if (b.close && (!b.dist_m || b.dist_chg_m)) return badCount(r, object, "(B)");
        see.ball = b;
        return true;
    }
    if (kind == "F" || kind == "G") {
        FUZZBALL_TRY(vals, readValues(r));
        if (vals.n != 2) return badCount(r, object, "a close landmark");
        FUZZBALL_CHECK(r.finish());
        see.close_landmarks.push_back(SeenCloseLandmark{kind == "G", vals.v[0], vals.v[1]});
        return true;
    }
    if (kind == "l") {
        if (name_size != 2 || !name[1].isAtom()) return r.error(name, "malformed line name");
        SeenLine line;
        const std::string_view which = name[1].text();
        if (which == "l") {
            line.line = field::LineId::Left;
        } else if (which == "r") {
            line.line = field::LineId::Right;
        } else if (which == "t") {
            line.line = field::LineId::Top;
        } else if (which == "b") {
            line.line = field::LineId::Bottom;
        } else {
            return r.error(name, "unknown line");
        }
        FUZZBALL_TRY(vals, readValues(r));
        if (vals.n == 1) {
            line.dir_deg = vals.v[0];
        } else if (vals.n == 2) {
            line.dist_m = vals.v[0];
            line.dir_deg = vals.v[1];
        } else {
            return badCount(r, object, "a line");
        }
        FUZZBALL_CHECK(r.finish());
        see.lines.push_back(line);
        return true;
    }
    return r.error(name, "unknown object");
}

}  // namespace

Result<SeeMessage> parseSee(const Sexp& message) {
    ListReader r(message, "see");
    FUZZBALL_CHECK(r.keyword("see"));
    SeeMessage see;
    FUZZBALL_TRY_ASSIGN(see.time, r.integer("time"));
    see.landmarks.reserve(message.size());
    while (!r.atEnd()) FUZZBALL_CHECK(readObject(r.next(), see, r));
    return see;
}

}  // namespace fuzzball::core::msg
