#include "server/protocol/coach_say.hpp"

#include <array>
#include <cctype>

namespace fuzzball::server {
namespace {

// A cursor over the datagram with the few tokens of rcssserver's CLANG lexer needed here.
struct Cursor {
    std::string_view s;
    size_t i = 0;

    void skipSpace() {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
    }
    bool take(char c) {
        skipSpace();
        if (i >= s.size() || s[i] != c) return false;
        ++i;
        return true;
    }
    std::string_view word() {
        skipSpace();
        const size_t b = i;
        while (i < s.size() && (std::isalpha(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
        return s.substr(b, i - b);
    }
    bool atEnd() {
        skipSpace();
        return i >= s.size();
    }
};

// The lexer's string token: "[0-9A-Za-z().+-*/?<>_ ]+"
bool stringChar(char c) {
    if (std::isalnum(static_cast<unsigned char>(c))) return true;
    for (char k : std::string_view("().+-*/?<>_ "))
        if (c == k) return true;
    return false;
}

bool readString(Cursor& c, std::string& out) {
    if (!c.take('"')) return false;
    const size_t b = c.i;
    while (c.i < c.s.size() && stringChar(c.s[c.i])) ++c.i;
    if (c.i == b || c.i >= c.s.size() || c.s[c.i] != '"') return false;
    out = std::string(c.s.substr(b, c.i - b));
    ++c.i;
    return true;
}

bool otherClangHead(std::string_view h) {
    constexpr std::array<std::string_view, 7> kHeads = {"meta", "info", "advice", "define",
                                                        "rule", "del", "unsupp"};
    for (std::string_view k : kHeads)
        if (h == k) return true;
    return false;
}

}  // namespace

CoachSay parseCoachSay(std::string_view datagram, int max_size) {
    Cursor c{datagram.substr(0, datagram.find('\0'))};
    CoachSay r;
    if (!c.take('(') || c.word() != "say" || !c.take('(')) return r;
    const std::string_view head = c.word();
    if (otherClangHead(head)) {
        r.kind = CoachSayKind::OtherClang;
        return r;
    }
    std::string text;
    if (head != "freeform" || !readString(c, text) || !c.take(')') || !c.take(')') || !c.atEnd())
        return r;
    if (static_cast<int>(text.size()) > max_size) return r;
    r.kind = CoachSayKind::Freeform;
    r.text = std::move(text);
    return r;
}

bool freeformAllowed(core::PlayMode mode, int time, int last_play_on_start, int wait_period,
                     int send_period) {
    if (mode != core::PlayMode::PlayOn) return true;
    const int period = time - last_play_on_start;
    if (period <= wait_period || wait_period <= 0) return false;
    return period % wait_period < send_period;
}

bool hearsFreeform(int clang_min, int clang_max) {
    auto holds = [&](int v) { return clang_min <= v && clang_max >= v; };
    return holds(7) || holds(8);
}

}  // namespace fuzzball::server
