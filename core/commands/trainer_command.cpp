// Trainer command parser and builders; see trainer_command.hpp.
#include "core/commands/trainer_command.hpp"

#include <charconv>

#include "core/commands/command_split.hpp"
#include "core/sexp.hpp"

namespace fuzzball::core {

namespace {

using R = Result<TrainerCommand>;

Error bad(const Sexp& at, size_t base, const char* what) {
    return makeError(what, base + (at.valid() ? at.offset() : 0));
}

std::optional<double> numAt(const Sexp& e, size_t i) {
    const Sexp a = e[i];
    if (!a.isAtom()) return std::nullopt;
    return parseNumber(a.text());
}

std::optional<int> intAt(const Sexp& e, size_t i) {
    auto v = numAt(e, i);
    if (!v) return std::nullopt;
    return wholeInt(*v);
}

bool onOff(const Sexp& e, bool& out) {
    if (e.size() != 2) return false;
    if (e[1].is("on")) out = true;
    else if (e[1].is("off")) out = false;
    else return false;
    return true;
}

// Numbers after the object: X Y [DIR [VX VY]]. Returns false on a bad count.
bool moveNumbers(const Sexp& e, size_t from, double& x, double& y, std::optional<double>& dir,
                 std::optional<double>& vx, std::optional<double>& vy) {
    const size_t n = e.size() - from;
    if (n != 2 && n != 3 && n != 5) return false;
    std::vector<double> v;
    for (size_t i = from; i < e.size(); ++i) {
        auto d = numAt(e, i);
        if (!d) return false;
        v.push_back(*d);
    }
    x = v[0];
    y = v[1];
    if (n >= 3) dir = v[2];
    if (n == 5) {
        vx = v[3];
        vy = v[4];
    }
    return true;
}

R parseMove(const Sexp& e, size_t base) {
    if (e.size() < 2 || !e[1].isList()) return bad(e, base, "move needs an object");
    const Sexp obj = e[1];
    if (obj.size() == 1 && obj[0].is("ball")) {
        trainer::MoveBall m;
        if (!moveNumbers(e, 2, m.x, m.y, m.dir, m.vx, m.vy))
            return bad(e, base, "move (ball) takes X Y [DIR [VX VY]]");
        return TrainerCommand(m);
    }
    if (obj.size() == 3 && obj[0].is("player") && obj[1].isAtom()) {
        trainer::MovePlayer m;
        m.team = std::string(obj[1].text());
        auto u = intAt(obj, 2);
        if (!u) return bad(obj[2], base, "bad uniform number");
        m.unum = *u;
        if (!moveNumbers(e, 2, m.x, m.y, m.dir, m.vx, m.vy))
            return bad(e, base, "move (player T U) takes X Y [DIR [VX VY]]");
        return TrainerCommand(m);
    }
    return bad(obj, base, "unknown object");
}

R parseOne(const CommandSpan& span, bool& unknown) {
    const size_t base = span.offset;
    auto doc = SexpDocument::parse(span.text);
    if (!doc) {
        Error err = doc.error();
        if (err.offset != Error::npos) err.offset += base;
        return err;
    }
    if (doc->roots().size() != 1) return makeError("expected one command", base);
    const Sexp e = doc->roots()[0];
    const std::string_view h = e.head();
    auto noArgs = [&](TrainerCommand c) -> R {
        if (e.size() != 1) return bad(e, base, "command takes no arguments");
        return c;
    };
    if (h == "init") {
        trainer::Init in;
        for (size_t i = 1; i < e.size(); ++i) {
            const Sexp o = e[i];
            if (o.isList() && o.head() == "version" && o.size() == 2) {
                auto v = numAt(o, 1);
                if (!v) return bad(o, base, "bad version");
                in.version = *v;
            } else {
                return bad(o, base, "bad init option");
            }
        }
        return TrainerCommand(in);
    }
    if (h == "start") return noArgs(trainer::Start{});
    if (h == "change_mode") {
        if (e.size() != 2 || !e[1].isAtom()) return bad(e, base, "change_mode takes MODE");
        return TrainerCommand(trainer::ChangeMode{std::string(e[1].text())});
    }
    if (h == "move") return parseMove(e, base);
    if (h == "look") return noArgs(trainer::Look{});
    if (h == "team_names") return noArgs(trainer::TeamNames{});
    if (h == "recover") return noArgs(trainer::Recover{});
    if (h == "check_ball") return noArgs(trainer::CheckBall{});
    if (h == "done") return noArgs(trainer::Done{});
    if (h == "say") {
        if (e.size() < 2) return bad(e, base, "say takes a message");
        if (e.size() == 2 && (e[1].isString() || e[1].isAtom()))
            return TrainerCommand(trainer::Say{std::string(e[1].text())});
        // unquoted multi-word message: keep the source text
        const std::string_view src = e.source();
        const size_t from = e[1].offset();
        return TrainerCommand(trainer::Say{std::string(src.substr(from, src.size() - 1 - from))});
    }
    if (h == "ear" || h == "eye") {
        bool on = false;
        if (!onOff(e, on)) return bad(e, base, "expected on|off");
        if (h == "ear") return TrainerCommand(trainer::Ear{on});
        return TrainerCommand(trainer::Eye{on});
    }
    if (h == "change_player_type") {
        if (e.size() != 4 || !e[1].isAtom()) return bad(e, base, "expected TEAM UNUM TYPE");
        auto u = intAt(e, 2);
        auto t = intAt(e, 3);
        if (!u || !t) return bad(e, base, "expected TEAM UNUM TYPE");
        return TrainerCommand(trainer::ChangePlayerType{std::string(e[1].text()), *u, *t});
    }
    unknown = true;
    return bad(e, base, "unknown command");
}

void num(std::string& out, double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

void moveTail(std::string& o, double x, double y, const std::optional<double>& dir,
              const std::optional<double>& vx, const std::optional<double>& vy) {
    o += ' ';
    num(o, x);
    o += ' ';
    num(o, y);
    if (dir || vx) {
        o += ' ';
        num(o, dir.value_or(0.0));
    }
    if (vx && vy) {
        o += ' ';
        num(o, *vx);
        o += ' ';
        num(o, *vy);
    }
    o += ')';
}

}  // namespace

ParsedTrainerCommands parseTrainerCommands(std::string_view datagram) {
    ParsedTrainerCommands out;
    SplitCommands split = splitCommands(datagram);
    for (const CommandSpan& span : split.spans) {
        bool unknown = false;
        R r = parseOne(span, unknown);
        if (!r) {
            out.error = TrainerParseError{unknown, r.error()};
            return out;
        }
        out.commands.push_back(std::move(r.value()));
    }
    if (split.error) out.error = TrainerParseError{false, *split.error};
    return out;
}

std::string toString(const TrainerCommand& c) {
    std::string o;
    std::visit(
        [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, trainer::Init>) {
                o += "(init (version ";
                num(o, v.version);
                o += "))";
            } else if constexpr (std::is_same_v<T, trainer::Start>) {
                o += "(start)";
            } else if constexpr (std::is_same_v<T, trainer::ChangeMode>) {
                o += "(change_mode " + v.mode + ")";
            } else if constexpr (std::is_same_v<T, trainer::MoveBall>) {
                o += "(move (ball)";
                moveTail(o, v.x, v.y, v.dir, v.vx, v.vy);
            } else if constexpr (std::is_same_v<T, trainer::MovePlayer>) {
                o += "(move (player " + v.team + " " + std::to_string(v.unum) + ")";
                moveTail(o, v.x, v.y, v.dir, v.vx, v.vy);
            } else if constexpr (std::is_same_v<T, trainer::Look>) {
                o += "(look)";
            } else if constexpr (std::is_same_v<T, trainer::TeamNames>) {
                o += "(team_names)";
            } else if constexpr (std::is_same_v<T, trainer::Recover>) {
                o += "(recover)";
            } else if constexpr (std::is_same_v<T, trainer::CheckBall>) {
                o += "(check_ball)";
            } else if constexpr (std::is_same_v<T, trainer::Say>) {
                o += "(say \"" + v.message + "\")";
            } else if constexpr (std::is_same_v<T, trainer::Ear>) {
                o += v.on ? "(ear on)" : "(ear off)";
            } else if constexpr (std::is_same_v<T, trainer::Eye>) {
                o += v.on ? "(eye on)" : "(eye off)";
            } else if constexpr (std::is_same_v<T, trainer::ChangePlayerType>) {
                o += "(change_player_type " + v.team + " " + std::to_string(v.unum) + " " +
                     std::to_string(v.type) + ")";
            } else {
                o += "(done)";
            }
        },
        c);
    return o;
}

}  // namespace fuzzball::core
