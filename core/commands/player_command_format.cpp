// Builders of player commands (the client side of reference 3.1); see player_command.hpp.
#include <charconv>

#include "core/commands/player_command.hpp"

namespace fuzzball::core {

namespace {

// Shortest text that reads back as the same double (commands must round-trip exactly).
void num(std::string& out, double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

struct Printer {
    std::string& o;
    void operator()(const cmd::Dash& c) {
        o += "(dash ";
        num(o, c.power);
        if (c.dir) {
            o += ' ';
            num(o, *c.dir);
        }
        o += ')';
    }
    void leg(char name, const cmd::Leg& l) {
        o += " (";
        o += name;
        o += ' ';
        num(o, l.power);
        o += ' ';
        num(o, l.dir);
        o += ')';
    }
    void operator()(const cmd::LegDash& c) {
        o += "(dash";
        if (c.left_first || !c.right) {
            if (c.left) leg('l', *c.left);
            if (c.right) leg('r', *c.right);
        } else {
            leg('r', *c.right);
            if (c.left) leg('l', *c.left);
        }
        o += ')';
    }
    void one(const char* name, double a) {
        o += '(';
        o += name;
        o += ' ';
        num(o, a);
        o += ')';
    }
    void two(const char* name, double a, double b) {
        o += '(';
        o += name;
        o += ' ';
        num(o, a);
        o += ' ';
        num(o, b);
        o += ')';
    }
    void operator()(const cmd::Turn& c) { one("turn", c.moment); }
    void operator()(const cmd::TurnNeck& c) { one("turn_neck", c.moment); }
    void operator()(const cmd::Kick& c) { two("kick", c.power, c.dir); }
    void operator()(const cmd::LongKick& c) { two("long_kick", c.power, c.dir); }
    void operator()(const cmd::Catch& c) { one("catch", c.dir); }
    void operator()(const cmd::Move& c) { two("move", c.x, c.y); }
    void operator()(const cmd::Tackle& c) {
        o += "(tackle ";
        num(o, c.power_or_dir);
        if (c.foul) o += *c.foul ? " on" : " off";
        o += ')';
    }
    void operator()(const cmd::Say& c) {
        if (c.quoted) o += "(say \"" + c.message + "\")";
        else o += "(say " + c.message + ")";
    }
    void operator()(const cmd::ChangeView& c) {
        o += "(change_view ";
        o += viewWidthName(c.width);
        if (c.quality) o += *c.quality == cmd::ViewQuality::High ? " high" : " low";
        o += ')';
    }
    void operator()(const cmd::ChangeFocus& c) { two("change_focus", c.dist, c.dir); }
    void operator()(const cmd::PointTo& c) {
        if (c.off) o += "(pointto off)";
        else two("pointto", c.dist, c.dir);
    }
    void operator()(const cmd::AttentionTo& c) {
        if (c.off) o += "(attentionto off)";
        else o += "(attentionto " + c.team + " " + std::to_string(c.unum) + ")";
    }
    void operator()(const cmd::SenseBody&) { o += "(sense_body)"; }
    void operator()(const cmd::Score&) { o += "(score)"; }
    void operator()(const cmd::Bye&) { o += "(bye)"; }
    void operator()(const cmd::Done&) { o += "(done)"; }
    void operator()(const cmd::SynchSee&) { o += "(synch_see)"; }
    void operator()(const cmd::GaussianSee&) { o += "(gaussian_see)"; }
    void operator()(const cmd::Compression& c) {
        o += "(compression " + std::to_string(c.level) + ")";
    }
    void operator()(const cmd::Clang& c) {
        o += "(clang (ver " + std::to_string(c.min) + " " + std::to_string(c.max) + "))";
    }
    void operator()(const cmd::Ear& c) {
        o += c.on ? "(ear (on" : "(ear (off";
        if (!c.team.empty()) o += " " + c.team;
        if (c.partial) o += *c.partial ? " partial" : " complete";
        o += "))";
    }
};

}  // namespace

std::string_view viewWidthName(cmd::ViewWidth w) {
    switch (w) {
        case cmd::ViewWidth::Narrow: return "narrow";
        case cmd::ViewWidth::Normal: return "normal";
        case cmd::ViewWidth::Wide: return "wide";
    }
    return "normal";
}

std::string toString(const PlayerCommand& c) {
    std::string out;
    std::visit(Printer{out}, c);
    return out;
}

}  // namespace fuzzball::core
