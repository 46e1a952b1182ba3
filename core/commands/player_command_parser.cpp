// Parser of player commands (reference 3.1) on top of SexpDocument; see player_command.hpp.
#include <cctype>

#include "core/commands/command_split.hpp"
#include "core/commands/player_command.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core {

namespace {

using R = Result<PlayerCommand>;

Error bad(const Sexp& at, size_t base, const char* what) {
    return makeError(what, base + (at.valid() ? at.offset() : 0));
}

// A number argument, or an error at its position.
Result<double> number(const Sexp& list, size_t i, size_t base) {
    const Sexp a = list[i];
    if (!a.isAtom()) return bad(a.valid() ? a : list, base, "expected a number");
    auto v = parseNumber(a.text());
    if (!v) return bad(a, base, "expected a finite number");
    return *v;
}

Result<int> integer(const Sexp& list, size_t i, size_t base) {
    auto d = number(list, i, base);
    if (!d) return d.error();
    const std::optional<int> v = wholeInt(*d);
    if (!v) return bad(list[i], base, "expected an integer");
    return *v;
}

bool sayCharOk(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == ' ' || c == '(' || c == ')' ||
           c == '.' || c == '+' || c == '-' || c == '*' || c == '/' || c == '?' || c == '<' ||
           c == '>' || c == '_';
}

R parseDash(const Sexp& e, size_t base) {
    const size_t n = e.size();
    if (n >= 2 && e[1].isList()) {
        cmd::LegDash d;
        for (size_t i = 1; i < n; ++i) {
            const Sexp leg = e[i];
            if (!leg.isList() || leg.size() != 3 || !(leg[0].is("l") || leg[0].is("r")))
                return bad(leg, base, "expected (l POWER DIR) or (r POWER DIR)");
            auto p = number(leg, 1, base);
            if (!p) return p.error();
            auto dir = number(leg, 2, base);
            if (!dir) return dir.error();
            auto& slot = leg[0].is("l") ? d.left : d.right;
            if (slot) return bad(leg, base, "leg given twice");
            slot = cmd::Leg{*p, *dir};
            if (i == 1) d.left_first = leg[0].is("l");
        }
        if (n > 3) return bad(e[3], base, "too many legs");
        return PlayerCommand(d);
    }
    if (n != 2 && n != 3) return bad(e, base, "dash takes POWER [DIR]");
    cmd::Dash d;
    auto p = number(e, 1, base);
    if (!p) return p.error();
    d.power = *p;
    if (n == 3) {
        auto dir = number(e, 2, base);
        if (!dir) return dir.error();
        d.dir = *dir;
    }
    return PlayerCommand(d);
}

template <class T>
R oneNumber(const Sexp& e, size_t base) {
    if (e.size() != 2) return bad(e, base, "expected one number");
    auto v = number(e, 1, base);
    if (!v) return v.error();
    T t;
    if constexpr (std::is_same_v<T, cmd::Catch>) t.dir = *v; else t.moment = *v;
    return PlayerCommand(t);
}

template <class T>
R twoNumbers(const Sexp& e, size_t base) {
    if (e.size() != 3) return bad(e, base, "expected two numbers");
    auto a = number(e, 1, base);
    if (!a) return a.error();
    auto b = number(e, 2, base);
    if (!b) return b.error();
    T t;
    if constexpr (std::is_same_v<T, cmd::Move>) {
        t.x = *a;
        t.y = *b;
    } else if constexpr (std::is_same_v<T, cmd::ChangeFocus> || std::is_same_v<T, cmd::PointTo>) {
        t.dist = *a;
        t.dir = *b;
    } else {
        t.power = *a;
        t.dir = *b;
    }
    return PlayerCommand(t);
}

R parseQuotedSay(const Sexp& e, size_t base) {
    if (e.size() != 2 || !e[1].isString()) return bad(e, base, "say takes one message");
    return PlayerCommand(cmd::Say{std::string(e[1].text()), true});
}

// `(say hello world)`: the span runs to the last ')' of the datagram.
R parseUnquotedSay(std::string_view span, size_t base) {
    size_t i = span.find("say") + 3;
    const size_t end = span.size() - 1;  // the closing ')'
    while (i < end && span[i] == ' ') ++i;
    size_t j = end;
    while (j > i && span[j - 1] == ' ') --j;
    std::string msg(span.substr(i, j - i));
    for (size_t k = 0; k < msg.size(); ++k)
        if (!sayCharOk(msg[k])) return makeError("illegal character in say", base + i + k);
    if (msg.empty()) return makeError("empty say", base);
    return PlayerCommand(cmd::Say{std::move(msg), false});
}

R parseChangeView(const Sexp& e, size_t base) {
    if (e.size() != 2 && e.size() != 3) return bad(e, base, "change_view takes WIDTH [QUALITY]");
    cmd::ChangeView c;
    const Sexp w = e[1];
    if (w.is("narrow")) c.width = cmd::ViewWidth::Narrow;
    else if (w.is("normal")) c.width = cmd::ViewWidth::Normal;
    else if (w.is("wide")) c.width = cmd::ViewWidth::Wide;
    else return bad(w, base, "unknown view width");
    if (e.size() == 3) {
        if (e[2].is("high")) c.quality = cmd::ViewQuality::High;
        else if (e[2].is("low")) c.quality = cmd::ViewQuality::Low;
        else return bad(e[2], base, "unknown view quality");
    }
    return PlayerCommand(c);
}

R parseTackle(const Sexp& e, size_t base) {
    if (e.size() != 2 && e.size() != 3) return bad(e, base, "tackle takes POWER [FOUL]");
    cmd::Tackle t;
    auto p = number(e, 1, base);
    if (!p) return p.error();
    t.power_or_dir = *p;
    if (e.size() == 3) {
        const Sexp f = e[2];
        if (f.is("on") || f.is("true")) t.foul = true;
        else if (f.is("off") || f.is("false")) t.foul = false;
        else return bad(f, base, "expected on|off|true|false");
    }
    return PlayerCommand(t);
}

R parsePointTo(const Sexp& e, size_t base) {
    if (e.size() == 2 && e[1].is("off")) return PlayerCommand(cmd::PointTo{true, 0, 0});
    return twoNumbers<cmd::PointTo>(e, base);
}

bool teamTokenOk(std::string_view t) {
    if (t.empty() || t.size() > 15) return false;
    for (char c : t)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '+'))
            return false;
    return true;
}

R parseAttentionTo(const Sexp& e, size_t base) {
    if (e.size() == 2 && e[1].is("off")) return PlayerCommand(cmd::AttentionTo{true, "", 0});
    if (e.size() != 3 || !e[1].isAtom() || !teamTokenOk(e[1].text()))
        return bad(e, base, "attentionto takes TEAM UNUM or off");
    auto u = integer(e, 2, base);
    if (!u) return u.error();
    return PlayerCommand(cmd::AttentionTo{false, std::string(e[1].text()), *u});
}

R parseEar(const Sexp& e, size_t base) {
    if (e.size() != 2 || !e[1].isList() || e[1].size() < 1 || e[1].size() > 3)
        return bad(e, base, "ear takes (on|off [TEAM] [partial|complete])");
    const Sexp l = e[1];
    cmd::Ear ear;
    if (l[0].is("on")) ear.on = true;
    else if (l[0].is("off")) ear.on = false;
    else return bad(l[0], base, "expected on|off");
    for (size_t i = 1; i < l.size(); ++i) {
        const Sexp a = l[i];
        if (!a.isAtom()) return bad(a, base, "bad ear argument");
        const auto t = a.text();
        if (t == "partial" || t == "p") ear.partial = true;
        else if (t == "complete" || t == "c") ear.partial = false;
        else if (i == 1 && teamTokenOk(t)) ear.team = std::string(t);
        else return bad(a, base, "bad ear argument");
    }
    return PlayerCommand(ear);
}

R parseClang(const Sexp& e, size_t base) {
    if (e.size() != 2 || !e[1].isList() || e[1].size() != 3 || !e[1][0].is("ver"))
        return bad(e, base, "clang takes (ver MIN MAX)");
    auto a = integer(e[1], 1, base);
    if (!a) return a.error();
    auto b = integer(e[1], 2, base);
    if (!b) return b.error();
    return PlayerCommand(cmd::Clang{*a, *b});
}

template <class T>
R noArgs(const Sexp& e, size_t base) {
    if (e.size() != 1) return bad(e[1], base, "command takes no arguments");
    return PlayerCommand(T{});
}

R parseOne(const CommandSpan& span) {
    const size_t base = span.offset;
    // The unquoted say cannot go through the S-expression reader (its text may hold parens).
    {
        size_t i = 1;
        while (i < span.text.size() && span.text[i] == ' ') ++i;
        if (span.text.compare(i, 4, "say ") == 0) {
            size_t k = i + 4;
            while (k < span.text.size() && span.text[k] == ' ') ++k;
            if (k < span.text.size() && span.text[k] != '"') return parseUnquotedSay(span.text, base);
        }
    }
    auto doc = SexpDocument::parse(span.text);
    if (!doc) {
        Error err = doc.error();
        if (err.offset != Error::npos) err.offset += base;
        return err;
    }
    if (doc->roots().size() != 1 || !doc->roots()[0].isList())
        return makeError("expected one command", base);
    const Sexp e = doc->roots()[0];
    const std::string_view h = e.head();
    if (h == "dash") return parseDash(e, base);
    if (h == "turn") return oneNumber<cmd::Turn>(e, base);
    if (h == "turn_neck") return oneNumber<cmd::TurnNeck>(e, base);
    if (h == "kick") return twoNumbers<cmd::Kick>(e, base);
    if (h == "long_kick") return twoNumbers<cmd::LongKick>(e, base);
    if (h == "catch") return oneNumber<cmd::Catch>(e, base);
    if (h == "move") return twoNumbers<cmd::Move>(e, base);
    if (h == "tackle") return parseTackle(e, base);
    if (h == "say") return parseQuotedSay(e, base);
    if (h == "change_view") return parseChangeView(e, base);
    if (h == "change_focus") return twoNumbers<cmd::ChangeFocus>(e, base);
    if (h == "pointto") return parsePointTo(e, base);
    if (h == "attentionto") return parseAttentionTo(e, base);
    if (h == "sense_body") return noArgs<cmd::SenseBody>(e, base);
    if (h == "score") return noArgs<cmd::Score>(e, base);
    if (h == "bye") return noArgs<cmd::Bye>(e, base);
    if (h == "done") return noArgs<cmd::Done>(e, base);
    if (h == "synch_see") return noArgs<cmd::SynchSee>(e, base);
    if (h == "gaussian_see") return noArgs<cmd::GaussianSee>(e, base);
    if (h == "compression") {
        if (e.size() != 2) return bad(e, base, "compression takes LEVEL");
        auto l = integer(e, 1, base);
        if (!l) return l.error();
        return PlayerCommand(cmd::Compression{*l});
    }
    if (h == "clang") return parseClang(e, base);
    if (h == "ear") return parseEar(e, base);
    return bad(e, base, "unknown command");
}

}  // namespace

ParsedCommands parsePlayerCommands(std::string_view datagram) {
    ParsedCommands out;
    SplitCommands split = splitCommands(datagram);
    for (const CommandSpan& span : split.spans) {
        R r = parseOne(span);
        if (!r) {
            out.error = r.error();
            return out;
        }
        out.commands.push_back(std::move(r.value()));
    }
    if (split.error) out.error = split.error;
    return out;
}

}  // namespace fuzzball::core
