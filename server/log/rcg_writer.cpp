// Game log writer; see rcg_writer.hpp.
#include "server/log/rcg_writer.hpp"

#include <cstdio>
#include <filesystem>

#include "core/geometry.hpp"
#include "core/number_format.hpp"
#include "core/sexp.hpp"
#include "server/log/log_files.hpp"
#include "server/sensors/visual_sensor.hpp"

namespace fuzzball::server {

namespace {

void num(std::string& o, double v) {
    o += ' ';
    core::appendNumber(o, v);
}

std::string numText(double v) {
    std::string s;
    core::appendNumber(s, v);
    return s;
}

double pos4(double v) { return core::quantize(v, 0.0001); }
double ang3(double radians) { return core::quantize(core::rad2deg(radians), 0.001); }

// A sent-off player keeps his view in the log (rcssserver's disable() leaves it).
bool showsOwnView(const Player& p) { return p.enabled || (p.state & kRedCard) != 0; }

}  // namespace

uint32_t displayState(const Player& p) {
    // a disabled player shows only his cards (rcssserver: DISABLE | YELLOW_CARD | RED_CARD)
    if (!p.enabled) return p.state & (kYellowCard | kRedCard);
    uint32_t state = p.state | kStand;
    if (p.goalie) state |= kGoalieBit;
    // rcssserver marks every player-ball collision with both bits
    if (p.collided_ball) state |= kBallCollide | kBallToPlayer;
    if (p.collided_player) state |= kPlayerCollide;
    if (p.collided_post) state |= kPostCollide;
    if (p.tackle_cycles > 0) state |= kTackle;
    if (p.foul_cycles > 0) state |= kFoulCharged;
    return state;
}

void appendShowPlayer(std::string& o, const World& w, const Player& p, int version) {
    o += " ((";
    o += p.sideChar();
    o += ' ';
    o += std::to_string(p.unum);
    o += ") ";
    o += std::to_string(p.type_id);
    const uint32_t state = displayState(p);
    char hex[16];
    if (state == 0) std::snprintf(hex, sizeof hex, " 0");
    else std::snprintf(hex, sizeof hex, " 0x%x", state);
    o += hex;
    num(o, pos4(p.body.pos.x()));
    num(o, pos4(p.body.pos.y()));
    num(o, pos4(p.body.vel.x()));
    num(o, pos4(p.body.vel.y()));
    num(o, ang3(p.body.body));
    num(o, ang3(p.body.neck));
    if (p.enabled && p.arm_pointing && p.arm_expires > 0) {
        num(o, pos4(p.arm_target.x()));
        num(o, pos4(p.arm_target.y()));
    }
    o += " (v ";
    o += p.view_high ? 'h' : 'l';
    num(o, showsOwnView(p) ? core::rad2deg(viewAngle(w, p)) : w.sp.visible_angle);
    o += ')';
    if (version >= 5) {
        o += " (fp";
        num(o, p.focus_dist);
        num(o, core::rad2deg(p.focus_dir));
        o += ')';
    }
    o += " (s";
    num(o, p.body.stamina);
    num(o, p.body.effort);
    num(o, p.body.recovery);
    num(o, p.body.capacity);
    o += ')';
    if (p.enabled && p.attention_side != Side::Neutral) {
        o += " (f ";
        o += sideText(p.attention_side);
        o += ' ';
        o += std::to_string(p.attention_unum);
        o += ')';
    }
    const CommandCounts& c = p.count;
    o += " (c";
    for (int v : {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say,
                  c.tackle, c.pointto, c.attentionto}) {
        o += ' ';
        o += std::to_string(v);
    }
    if (version >= 5) {
        o += ' ';
        o += std::to_string(c.change_focus);
    }
    o += "))";
}

void appendShowBody(std::string& o, const World& w, int version) {
    o += " ((b)";
    num(o, pos4(w.ball.pos.x()));
    num(o, pos4(w.ball.pos.y()));
    num(o, pos4(w.ball.vel.x()));
    num(o, pos4(w.ball.vel.y()));
    o += ')';
    for (const Player& p : w.players) appendShowPlayer(o, w, p, version);
}

std::string jsonQuote(std::string_view s) {
    std::string o = "\"";
    for (char c : s) {
        switch (c) {
            case '"': o += "\\\""; break;
            case '\\': o += "\\\\"; break;
            case '\n': o += "\\n"; break;
            case '\t': o += "\\t"; break;
            case '\r': o += "\\r"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
                    o += buf;
                } else {
                    o += c;
                }
        }
    }
    return o + "\"";
}

std::string sexpParamsToJson(std::string_view sexp) {
    auto doc = core::SexpDocument::parse(sexp);
    if (!doc || doc->roots().empty()) return "{}";
    const core::Sexp root = doc->roots()[0];
    auto isBool = [](std::string_view name) {
        for (const auto* table : {&core::serverParamInfo(), &core::playerParamInfo()})
            for (const auto& info : *table)
                if (info.name == name) return info.kind == core::ParamKind::Bool;
        return false;
    };
    std::string o = "{" + jsonQuote(root.head()) + ":{";
    bool first = true;
    for (size_t i = 1; i < root.size(); ++i) {
        const core::Sexp e = root[i];
        if (!e.isList() || e.size() != 2) continue;
        if (!first) o += ',';
        first = false;
        o += jsonQuote(e.head()) + ':';
        const core::Sexp v = e[1];
        if (v.isString()) o += jsonQuote(v.text());
        else if (isBool(e.head())) o += v.text() == "0" ? "false" : "true";
        else o += std::string(v.text());
    }
    return o + "}}";
}

// ---- RcgWriter -----------------------------------------------------------------------

RcgWriter::RcgWriter(const World& w, std::time_t start) : start_(start) {
    const core::ServerParams& sp = w.sp;
    if (!sp.game_logging) return;
    version_ = sp.game_log_version;
    json_ = version_ < 0;
    if (!json_ && version_ != 5 && version_ != 6) version_ = 6;  // older binary formats: not written
    fixed_ = sp.game_log_fixed;
    dated_ = sp.game_log_dated;
    dir_ = sp.game_log_dir;
    date_format_ = sp.log_date_format;
    record_messages_ = sp.record_messages;
    compression_ = sp.game_log_compression;
    std::error_code ec;
    if (!dir_.empty()) std::filesystem::create_directories(dir_, ec);
    const std::string name = (fixed_ ? sp.game_log_fixed_name : std::string("incomplete")) + ".rcg";
    path_ = joinDir(dir_, name) + (compression_ > 0 ? ".gz" : "");
    if (!file_.open(path_, compression_)) return;
    if (json_) {
        file_.write("[");
        emit("{\"version\":\"19.0.0\"}");
        emit("{\"timestamp\":" + jsonQuote(dateStamp("%Y-%m-%dT%H:%M:%S%z", start_)) + "}");
        emit(sexpParamsToJson(core::serializeServerParams(sp, 999)));
        emit(sexpParamsToJson(core::serializePlayerParams(w.pp)));
        for (const auto& t : w.types) emit(sexpParamsToJson(core::serializePlayerType(t)));
    } else {
        emit(version_ == 5 ? "ULG5" : "ULG6");
        emit(core::serializeServerParams(sp, 999));
        emit(core::serializePlayerParams(w.pp));
        for (const auto& t : w.types) emit(core::serializePlayerType(t));
    }
    file_.flush();
}

void RcgWriter::emit(const std::string& record) {
    if (json_) {
        file_.write(first_element_ ? "\n" : ",\n");
        first_element_ = false;
        file_.write(record);
    } else {
        file_.write(record);
        file_.write("\n");
    }
}

std::string RcgWriter::teamRecord(const World& w) const {
    const Team& l = w.teams[0];
    const Team& r = w.teams[1];
    const bool pens = l.pen_score + l.pen_miss > 0 || r.pen_score + r.pen_miss > 0;
    if (json_) {
        auto team = [&](const char* key, const Team& t) {
            std::string o = jsonQuote(key) + ":{\"name\":" + (t.name.empty() ? "null" : jsonQuote(t.name)) +
                            ",\"score\":" + std::to_string(t.score);
            if (t.pen_score + t.pen_miss > 0)
                o += ",\"pen_score\":" + std::to_string(t.pen_score) + ",\"pen_miss\":" + std::to_string(t.pen_miss);
            return o + "}";
        };
        std::string o = "{\"team\":{\"time\":" + std::to_string(w.time);
        if (w.stoppage > 0) o += ",\"stime\":" + std::to_string(w.stoppage);
        return o + "," + team("l", l) + "," + team("r", r) + "}}";
    }
    std::string o = "(team " + std::to_string(w.time) + " " + (l.name.empty() ? "null" : l.name) + " " +
                    (r.name.empty() ? "null" : r.name) + " " + std::to_string(l.score) + " " +
                    std::to_string(r.score);
    if (pens)
        o += " " + std::to_string(l.pen_score) + " " + std::to_string(l.pen_miss) + " " +
             std::to_string(r.pen_score) + " " + std::to_string(r.pen_miss);
    return o + ")";
}

std::string RcgWriter::playModeRecord(const World& w) const {
    const std::string mode(core::playModeName(w.mode));
    if (!json_) return "(playmode " + std::to_string(w.time) + " " + mode + ")";
    std::string o = "{\"playmode\":{\"time\":" + std::to_string(w.time);
    if (w.stoppage > 0) o += ",\"stime\":" + std::to_string(w.stoppage);
    return o + ",\"mode\":" + jsonQuote(mode) + "}}";
}

std::string RcgWriter::showRecord(const World& w) const {
    if (!json_) {
        std::string o = "(show " + std::to_string(w.time);
        appendShowBody(o, w, version_ == 5 ? 4 : 5);
        return o + ")";
    }
    std::string o = "{\"show\":{\"time\":" + std::to_string(w.time);
    if (w.stoppage > 0) o += ",\"stime\":" + std::to_string(w.stoppage);
    o += ",\"ball\":{\"x\":" + numText(pos4(w.ball.pos.x())) + ",\"y\":" + numText(pos4(w.ball.pos.y())) +
         ",\"vx\":" + numText(pos4(w.ball.vel.x())) + ",\"vy\":" + numText(pos4(w.ball.vel.y())) + "}";
    o += ",\"players\":[";
    bool first = true;
    for (const Player& p : w.players) {
        if (!first) o += ',';
        first = false;
        o += "{\"side\":" + jsonQuote(sideText(p.side)) + ",\"unum\":" + std::to_string(p.unum) +
             ",\"type\":" + std::to_string(p.type_id) + ",\"state\":" + std::to_string(displayState(p));
        o += ",\"x\":" + numText(pos4(p.body.pos.x())) + ",\"y\":" + numText(pos4(p.body.pos.y())) +
             ",\"vx\":" + numText(pos4(p.body.vel.x())) + ",\"vy\":" + numText(pos4(p.body.vel.y())) +
             ",\"body\":" + numText(ang3(p.body.body)) + ",\"neck\":" + numText(ang3(p.body.neck));
        if (p.enabled && p.arm_pointing && p.arm_expires > 0)
            o += ",\"px\":" + numText(pos4(p.arm_target.x())) + ",\"py\":" + numText(pos4(p.arm_target.y()));
        const double vw = showsOwnView(p) ? core::rad2deg(viewAngle(w, p)) : w.sp.visible_angle;
        o += ",\"vq\":" + jsonQuote(p.view_high ? "h" : "l") + ",\"vw\":" + numText(core::quantize(vw, 0.001));
        o += ",\"stamina\":" + numText(p.body.stamina) + ",\"effort\":" + numText(p.body.effort) +
             ",\"recovery\":" + numText(p.body.recovery) + ",\"capacity\":" + numText(p.body.capacity);
        if (p.enabled && p.attention_side != Side::Neutral)
            o += ",\"fside\":" + jsonQuote(sideText(p.attention_side)) + ",\"fnum\":" + std::to_string(p.attention_unum);
        const CommandCounts& c = p.count;
        const std::pair<const char*, int> counts[] = {
            {"kick", c.kick}, {"dash", c.dash}, {"turn", c.turn}, {"catch", c.catch_}, {"move", c.move},
            {"turn_neck", c.turn_neck}, {"change_view", c.change_view}, {"say", c.say},
            {"tackle", c.tackle}, {"pointto", c.pointto}, {"attentionto", c.attentionto},
            {"change_focus", c.change_focus}};
        for (const auto& [k, v] : counts) o += "," + jsonQuote(k) + ":" + std::to_string(v);
        o += '}';
    }
    return o + "]}}";
}

std::string RcgWriter::msgRecord(const World& w, int board, std::string_view text) const {
    if (json_) {
        std::string o = "{\"msg\":{\"time\":" + std::to_string(w.time);
        if (w.stoppage > 0) o += ",\"stime\":" + std::to_string(w.stoppage);
        return o + ",\"board\":" + std::to_string(board) + ",\"message\":" + jsonQuote(text) + "}}";
    }
    std::string t(text);
    for (char& c : t)
        if (c == '\n') c = ' ';
    return "(msg " + std::to_string(w.time) + " " + std::to_string(board) + " \"" + t + "\")";
}

void RcgWriter::writeCycle(const World& w) {
    if (!file_.isOpen() || w.mode == core::PlayMode::BeforeKickOff) return;
    // One show in time_over, then nothing (rcssserver's wrote_final_cycle).
    if (w.mode == core::PlayMode::TimeOver) {
        if (wrote_final_) return;
        wrote_final_ = true;
    }
    if (w.mode != last_mode_) {
        last_mode_ = w.mode;
        emit(playModeRecord(w));
    }
    const Team& l = w.teams[0];
    const Team& r = w.teams[1];
    const std::string key = l.name + "\n" + r.name + "\n" + std::to_string(l.score) + " " + std::to_string(r.score) +
                            " " + std::to_string(l.pen_score + l.pen_miss) + " " + std::to_string(r.pen_score + r.pen_miss);
    if (key != last_team_) {
        last_team_ = key;
        emit(teamRecord(w));
    }
    emit(showRecord(w));
}

void RcgWriter::message(const World& w, int board, std::string_view text, bool force) {
    if (!file_.isOpen() || (!force && !record_messages_)) return;
    emit(msgRecord(w, board, text));
}

void RcgWriter::close(const World& w) {
    if (!file_.isOpen()) return;
    const std::string result = matchName(w);
    message(w, 1, "(result " + dateStamp("%Y%m%d%H%M", start_) + " " + result + ")", true);
    emit(teamRecord(w));
    if (json_) file_.write("\n]\n");
    file_.close();
    if (!fixed_) {
        const std::string final_name = joinDir(dir_, (dated_ ? dateStamp(date_format_, start_) : "") + result + ".rcg") +
                                       (compression_ > 0 ? ".gz" : "");
        if (std::rename(path_.c_str(), final_name.c_str()) == 0) path_ = final_name;
    }
}

}  // namespace fuzzball::server
