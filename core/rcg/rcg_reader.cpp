// Text game-log reader; see rcg_reader.hpp.
#include "core/rcg/rcg_reader.hpp"

#include <charconv>
#include <climits>
#include <exception>
#include <fstream>
#include <iterator>

#include "core/messages/list_reader.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core::rcg {

namespace {

using msg::ListReader;

Result<uint32_t> readState(ListReader& r) {
    const Sexp at = r.peek();
    FUZZBALL_TRY(t, r.atom("player state"));
    std::string_view digits = t;
    int base = 10;
    if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
        digits.remove_prefix(2);
        base = 16;
    }
    uint32_t v = 0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v, base);
    if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size()) {
        return r.error(at, "bad player state");
    }
    return v;
}

Result<msg::Side> readSide(ListReader& r) {
    const Sexp at = r.peek();
    FUZZBALL_TRY(t, r.atom("side"));
    if (auto s = msg::sideFromText(t)) return *s;
    return r.error(at, "expected side l or r, got");
}

Result<bool> readPlayer(const Sexp& obj, ShowPlayer& p) {
    ListReader r(obj, "show player");
    const Sexp name = r.next();
    if (!name.isList()) return r.error(name, "expected (SIDE UNUM), got");
    ListReader n(name, "show player name");
    FUZZBALL_TRY_ASSIGN(p.side, readSide(n));
    FUZZBALL_TRY_ASSIGN(p.unum, n.integer("uniform number"));
    FUZZBALL_CHECK(n.finish());
    FUZZBALL_TRY_ASSIGN(p.type, r.integer("player type"));
    FUZZBALL_TRY_ASSIGN(p.state, readState(r));
    FUZZBALL_TRY_ASSIGN(p.x_m, r.number("x"));
    FUZZBALL_TRY_ASSIGN(p.y_m, r.number("y"));
    FUZZBALL_TRY_ASSIGN(p.vx_m_per_cycle, r.number("vx"));
    FUZZBALL_TRY_ASSIGN(p.vy_m_per_cycle, r.number("vy"));
    FUZZBALL_TRY_ASSIGN(p.body_deg, r.number("body"));
    FUZZBALL_TRY_ASSIGN(p.neck_deg, r.number("neck"));
    if (r.nextIsNumber()) {
        FUZZBALL_TRY_ASSIGN(p.point_x_m, r.number("point x"));
        FUZZBALL_TRY_ASSIGN(p.point_y_m, r.number("point y"));
    }
    bool have_view = false, have_stamina = false, have_counts = false;
    while (!r.atEnd()) {
        const Sexp e = r.next();
        const std::string_view h = e.head();
        ListReader l(e, "show player");
        l.skip();
        if (h == "v") {
            const Sexp qa = l.peek();
            FUZZBALL_TRY(q, l.atom("view quality"));
            if (q == "h") {
                p.view_quality = msg::ViewQuality::High;
            } else if (q == "l") {
                p.view_quality = msg::ViewQuality::Low;
            } else {
                return l.error(qa, "view quality must be h or l, got");
            }
            FUZZBALL_TRY_ASSIGN(p.view_width_deg, l.number("view width"));
            have_view = true;
        } else if (h == "fp") {
            FUZZBALL_TRY_ASSIGN(p.focus_point_dist_m, l.number("focus point distance"));
            FUZZBALL_TRY_ASSIGN(p.focus_point_dir_deg, l.number("focus point direction"));
        } else if (h == "s") {
            FUZZBALL_TRY_ASSIGN(p.stamina, l.number("stamina"));
            FUZZBALL_TRY_ASSIGN(p.effort, l.number("effort"));
            FUZZBALL_TRY_ASSIGN(p.recovery, l.number("recovery"));
            if (!l.atEnd()) FUZZBALL_TRY_ASSIGN(p.capacity, l.number("capacity"));
            have_stamina = true;
        } else if (h == "f") {
            FUZZBALL_TRY_ASSIGN(p.attention_side, readSide(l));
            FUZZBALL_TRY_ASSIGN(p.attention_unum, l.integer("attention uniform number"));
        } else if (h == "c") {
            p.count_size = 0;
            while (!l.atEnd()) {
                if (p.count_size == static_cast<int>(p.counts.size())) {
                    return l.error(l.peek(), "too many counters");
                }
                FUZZBALL_TRY_ASSIGN(p.counts[p.count_size], l.integer("counter"));
                ++p.count_size;
            }
            have_counts = true;
        } else {
            return r.error(e, "unknown player entry");
        }
        FUZZBALL_CHECK(l.finish());
    }
    if (!have_view) return r.missing("(v ...)");
    if (!have_stamina) return r.missing("(s ...)");
    if (!have_counts) return r.missing("(c ...)");
    return true;
}

Result<Show> parseShow(const Sexp& line, int version) {
    ListReader r(line, "show");
    r.skip();
    Show show;
    FUZZBALL_TRY_ASSIGN(show.time, r.integer("time"));
    bool have_ball = false;
    show.players.reserve(22);
    while (!r.atEnd()) {
        const Sexp obj = r.next();
        const Sexp name = obj.isList() ? obj[0] : Sexp();
        if (!name.isList()) return r.error(obj, "expected ((b) ...) or ((SIDE UNUM) ...), got");
        if (name.head() == "b" && name.size() == 1) {
            if (have_ball) return r.error(obj, "second ball:");
            ListReader b(obj, "show ball");
            b.skip();
            FUZZBALL_TRY_ASSIGN(show.ball.x_m, b.number("ball x"));
            FUZZBALL_TRY_ASSIGN(show.ball.y_m, b.number("ball y"));
            FUZZBALL_TRY_ASSIGN(show.ball.vx_m_per_cycle, b.number("ball vx"));
            FUZZBALL_TRY_ASSIGN(show.ball.vy_m_per_cycle, b.number("ball vy"));
            FUZZBALL_CHECK(b.finish());
            have_ball = true;
        } else if (name.head() == "pm" || name.head() == "tm") {
            return r.error(obj, "unexpected monitor entry");
        } else {
            ShowPlayer p;
            FUZZBALL_CHECK(readPlayer(obj, p));
            // ULG6 (monitor v5 body) has 12 counters, ULG5 (v4) 11.
            const int expected = version >= 6 ? 12 : 11;
            if (p.count_size != expected) {
                return r.error(obj, "expected " + std::to_string(expected) + " counters in");
            }
            show.players.push_back(p);
        }
    }
    if (!have_ball) return r.missing("((b) ...)");
    return show;
}

Result<PlayModeRecord> parsePlayMode(const Sexp& line) {
    ListReader r(line, "playmode");
    r.skip();
    PlayModeRecord pm;
    FUZZBALL_TRY_ASSIGN(pm.time, r.integer("time"));
    const Sexp at = r.peek();
    FUZZBALL_TRY(name, r.atom("play mode"));
    const auto mode = playModeFromName(name);
    if (!mode) return r.error(at, "unknown play mode");
    pm.mode = *mode;
    FUZZBALL_CHECK(r.finish());
    return pm;
}

Result<TeamRecord> parseTeam(const Sexp& line) {
    ListReader r(line, "team");
    r.skip();
    TeamRecord t;
    FUZZBALL_TRY_ASSIGN(t.time, r.integer("time"));
    FUZZBALL_TRY(left, r.atom("left team name"));
    FUZZBALL_TRY(right, r.atom("right team name"));
    t.left = left == "null" ? std::string() : std::string(left);
    t.right = right == "null" ? std::string() : std::string(right);
    FUZZBALL_TRY_ASSIGN(t.left_score, r.integer("left score"));
    FUZZBALL_TRY_ASSIGN(t.right_score, r.integer("right score"));
    if (!r.atEnd()) {
        std::array<int, 4> pen{};
        for (int& v : pen) FUZZBALL_TRY_ASSIGN(v, r.integer("penalty count"));
        t.penalties = pen;
    }
    FUZZBALL_CHECK(r.finish());
    return t;
}

bool isDigits(std::string_view s) {
    if (s.empty()) return false;
    for (char c : s) {
        if (c < '0' || c > '9') return false;
    }
    return true;
}

// `(msg T BOARD "TEXT")` by hand: the text may hold unescaped quotes and arbitrary bytes.
Result<MsgRecord> parseMsg(std::string_view line) {
    auto fail = [](const char* what, size_t off) { return makeError(std::string("msg: ") + what, off); };
    size_t pos = 4;  // after "(msg"
    auto field = [&](int& out, const char* what) -> Result<bool> {
        while (pos < line.size() && line[pos] == ' ') ++pos;
        const size_t start = pos;
        while (pos < line.size() && line[pos] != ' ') ++pos;
        const std::string_view t = line.substr(start, pos - start);
        if (!isDigits(t) || t.size() > 9) return fail(what, start);
        out = std::stoi(std::string(t));
        return true;
    };
    MsgRecord m;
    FUZZBALL_CHECK(field(m.time, "bad time"));
    FUZZBALL_CHECK(field(m.board, "bad board"));
    while (pos < line.size() && line[pos] == ' ') ++pos;
    if (pos >= line.size() || line[pos] != '"') return fail("expected a quoted text", pos);
    if (line.size() < pos + 3 || line.substr(line.size() - 2) != "\")") {
        return fail("text must end with \")", line.size());
    }
    m.text = std::string(line.substr(pos + 1, line.size() - 2 - (pos + 1)));
    return m;
}

std::string_view headWord(std::string_view line) {
    if (line.empty() || line[0] != '(') return {};
    size_t end = 1;
    while (end < line.size() && line[end] != ' ' && line[end] != '(' && line[end] != ')') ++end;
    return line.substr(1, end - 1);
}

template <class T, class Sink>
Result<bool> append(Result<T> r, Sink sink) {
    if (!r) return r.error();
    sink(std::move(*r));
    return true;
}

}  // namespace

Result<bool> parseLine(std::string_view line, GameLog& log) {
    const std::string_view head = headWord(line);
    if (head == "msg") {
        return append(parseMsg(line), [&](MsgRecord&& m) { log.messages.push_back(std::move(m)); });
    }
    auto doc = SexpDocument::parse(line);
    if (!doc) return doc.error();
    if (doc->roots().size() != 1) {
        return makeError("expected one expression per line",
                         doc->roots().empty() ? 0 : doc->roots()[1].offset());
    }
    const Sexp root = doc->roots()[0];
    if (head == "show") {
        return append(parseShow(root, log.version),
                      [&](Show&& v) { log.shows.push_back(std::move(v)); });
    }
    if (head == "playmode") {
        return append(parsePlayMode(root), [&](PlayModeRecord&& v) { log.play_modes.push_back(v); });
    }
    if (head == "team") {
        return append(parseTeam(root), [&](TeamRecord&& v) { log.teams.push_back(std::move(v)); });
    }
    if (head == "server_param") {
        return append(parseServerParams(root),
                      [&](ServerParams&& v) { log.server_params = std::move(v); });
    }
    if (head == "player_param") {
        return append(parsePlayerParams(root),
                      [&](PlayerParams&& v) { log.player_params = std::move(v); });
    }
    if (head == "player_type") {
        return append(parsePlayerType(root),
                      [&](PlayerType&& v) { log.player_types.push_back(v); });
    }
    return makeError("unknown record '" + std::string(head.substr(0, 40)) + "'", 0);
}

Result<GameLog> readGameLog(std::string_view text) {
    try {
        GameLog log;
        size_t pos = 0;
        int line_no = 0;
        auto located = [&](const Error& e, size_t line_start) {
            std::string m = "line " + std::to_string(line_no) + ": " + e.message;
            return makeError(std::move(m),
                             e.offset == Error::npos ? line_start : line_start + e.offset);
        };
        while (pos < text.size()) {
            size_t end = text.find('\n', pos);
            if (end == std::string_view::npos) end = text.size();
            std::string_view line = text.substr(pos, end - pos);
            const size_t start = pos;
            pos = end + 1;
            ++line_no;
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            if (line_no == 1) {
                if (line == "ULG6") {
                    log.version = 6;
                } else if (line == "ULG5") {
                    log.version = 5;
                } else {
                    return located(makeError("not a ULG5/ULG6 text log (header '" +
                                                 std::string(line.substr(0, 16)) + "')",
                                             0),
                                   start);
                }
                continue;
            }
            if (line.empty()) continue;
            auto rec = parseLine(line, log);
            if (!rec) return located(rec.error(), start);
        }
        if (line_no == 0) return makeError("empty game log", 0);
        log.line_count = line_no;
        return log;
    } catch (const std::exception& e) {
        return makeError(std::string("internal error: ") + e.what(), 0);
    }
}

Result<GameLog> readGameLogFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError("cannot open " + path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto log = readGameLog(text);
    if (!log) return makeError(path + ": " + log.error().message, log.error().offset);
    return log;
}

}  // namespace fuzzball::core::rcg
