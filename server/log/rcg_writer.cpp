// Game log writer; see rcg_writer.hpp.
#include "server/log/rcg_writer.hpp"

#include <cstdio>

#include "core/geometry.hpp"
#include "core/number_format.hpp"
#include "server/log/log_files.hpp"
#include "server/sensors/visual_sensor.hpp"

namespace fuzzball::server {

namespace {

void num(std::string& o, double v) {
    o += ' ';
    core::appendNumber(o, v);
}

}  // namespace

void appendShowPlayer(std::string& o, const World& w, const Player& p) {
    o += " ((";
    o += p.sideChar();
    o += ' ';
    o += std::to_string(p.unum);
    o += ") ";
    o += std::to_string(p.type_id);
    uint32_t state = 0;
    if (p.enabled) {
        state = p.state | kStand;
        if (p.goalie) state |= kGoalieBit;
        if (p.collided_ball) state |= kBallCollide;
        if (p.collided_player) state |= kPlayerCollide;
        if (p.collided_post) state |= kPostCollide;
        if (p.tackle_cycles > 0) state |= kTackle;
        if (p.foul_cycles > 0) state |= kFoulCharged;
    }
    char hex[16];
    if (state == 0) std::snprintf(hex, sizeof hex, " 0");
    else std::snprintf(hex, sizeof hex, " 0x%x", state);
    o += hex;
    num(o, core::quantize(p.body.pos.x(), 0.0001));
    num(o, core::quantize(p.body.pos.y(), 0.0001));
    num(o, core::quantize(p.body.vel.x(), 0.0001));
    num(o, core::quantize(p.body.vel.y(), 0.0001));
    num(o, core::quantize(core::rad2deg(p.body.body), 0.001));
    num(o, core::quantize(core::rad2deg(p.body.neck), 0.001));
    if (p.enabled && p.arm_pointing && p.arm_expires > 0) {
        num(o, core::quantize(p.arm_target.x(), 0.0001));
        num(o, core::quantize(p.arm_target.y(), 0.0001));
    }
    o += " (v ";
    o += p.view_high ? 'h' : 'l';
    num(o, p.enabled ? core::rad2deg(viewAngle(w, p)) : w.sp.visible_angle);
    o += ") (fp";
    num(o, p.focus_dist);
    num(o, core::rad2deg(p.focus_dir));
    o += ") (s";
    num(o, p.body.stamina);
    num(o, p.body.effort);
    num(o, p.body.recovery);
    num(o, p.body.capacity);
    o += ')';
    if (p.enabled && p.attention_side != 0) {
        o += " (f ";
        o += p.attention_side > 0 ? 'l' : 'r';
        o += ' ';
        o += std::to_string(p.attention_unum);
        o += ')';
    }
    const CommandCounts& c = p.count;
    o += " (c";
    for (int v : {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say,
                  c.tackle, c.pointto, c.attentionto, c.change_focus}) {
        o += ' ';
        o += std::to_string(v);
    }
    o += "))";
}

RcgWriter::RcgWriter(const World& w) {
    if (!w.sp.game_logging) return;
    fixed_ = w.sp.game_log_fixed;
    dated_ = w.sp.game_log_dated;
    dir_ = w.sp.game_log_dir;
    date_format_ = w.sp.log_date_format;
    const std::string name = fixed_ ? (dated_ ? dateStamp(date_format_) : "") + w.sp.game_log_fixed_name + ".rcg"
                                    : std::string("incomplete.rcg");
    path_ = joinDir(dir_, name);
    file_ = std::fopen(path_.c_str(), "w");
    if (!file_) return;
    std::string h = "ULG6\n";
    h += core::serializeServerParams(w.sp, 999) + "\n";
    h += core::serializePlayerParams(w.pp) + "\n";
    for (const auto& t : w.types) h += core::serializePlayerType(t) + "\n";
    std::fputs(h.c_str(), file_);
}

RcgWriter::~RcgWriter() {
    if (file_) std::fclose(file_);
}

void RcgWriter::teamLine(const World& w) {
    std::string t = std::to_string(w.time) + " " +
                    (w.teams[0].name.empty() ? "null" : w.teams[0].name) + " " +
                    (w.teams[1].name.empty() ? "null" : w.teams[1].name) + " " +
                    std::to_string(w.teams[0].score) + " " + std::to_string(w.teams[1].score);
    const std::string key = t.substr(t.find(' '));
    if (key == last_team_) return;
    last_team_ = key;
    buf_ += "(team " + t + ")\n";
}

void RcgWriter::writeCycle(const World& w) {
    if (!file_ || w.mode == core::PlayMode::BeforeKickOff) return;
    buf_.clear();
    if (w.mode != last_mode_) {
        last_mode_ = w.mode;
        buf_ += "(playmode " + std::to_string(w.time) + " " + std::string(core::playModeName(w.mode)) + ")\n";
    }
    teamLine(w);
    buf_ += "(show " + std::to_string(w.time) + " ((b)";
    num(buf_, core::quantize(w.ball.pos.x(), 0.0001));
    num(buf_, core::quantize(w.ball.pos.y(), 0.0001));
    num(buf_, core::quantize(w.ball.vel.x(), 0.0001));
    num(buf_, core::quantize(w.ball.vel.y(), 0.0001));
    buf_ += ')';
    for (const Player& p : w.players) appendShowPlayer(buf_, w, p);
    buf_ += ")\n";
    std::fwrite(buf_.data(), 1, buf_.size(), file_);
}

void RcgWriter::close(const World& w) {
    if (!file_) return;
    const std::string result = matchName(w);
    std::string tail = "(msg " + std::to_string(w.time) + " 1 \"(result " + dateStamp("%Y%m%d%H%M") +
                       " " + result + ")\")\n";
    last_team_.clear();
    buf_.clear();
    teamLine(w);
    tail += buf_;
    std::fputs(tail.c_str(), file_);
    std::fclose(file_);
    file_ = nullptr;
    if (!fixed_) {
        const std::string final_name =
            joinDir(dir_, (dated_ ? dateStamp(date_format_) : "") + result + ".rcg");
        std::rename(path_.c_str(), final_name.c_str());
    }
}

}  // namespace fuzzball::server
