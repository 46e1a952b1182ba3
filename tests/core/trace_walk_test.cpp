// Walks every line recorded from the real rcssserver 19 (../shared/rcss-traces/*/*.log):
// every received message must parse, every sent command must be a valid S-expression, and
// for see / sense_body / fullstate the parsed fields are checked against the raw text
// (extracted independently here) and against truth.jsonl.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "core/field.hpp"
#include "core/messages/server_message.hpp"
#include "core/sexp.hpp"
#include "tests/core/shared_data.hpp"

namespace fuzzball::core {
namespace {

using test::LogLine;

struct ScenarioLogs {
    std::string name;
    std::filesystem::path dir;
    std::vector<std::pair<std::string, std::vector<LogLine>>> logs;  // file name -> lines
};

std::vector<ScenarioLogs> loadAll(const std::filesystem::path& shared) {
    std::vector<ScenarioLogs> out;
    for (const auto& dir : test::scenarioDirs(shared)) {
        ScenarioLogs s;
        s.name = dir.filename().string();
        s.dir = dir;
        for (const auto& file : test::filesWithExtension(dir, ".log")) {
            std::string err;
            auto lines = test::readLog(file, &err);
            EXPECT_TRUE(err.empty()) << err;
            s.logs.emplace_back(file.filename().string(), std::move(lines));
        }
        out.push_back(std::move(s));
    }
    return out;
}

// The message's first word, read by hand (and "ok look" / "ok team_names").
std::string rawType(const std::string& m) {
    size_t end = 1;
    while (end < m.size() && m[end] != ' ' && m[end] != ')') ++end;
    std::string head = m.substr(1, end - 1);
    if (head == "ok") {
        if (m.rfind("(ok look ", 0) == 0) return "ok look";
        if (m.rfind("(ok team_names", 0) == 0) return "ok team_names";
    }
    return head;
}

TEST(TraceWalk, EveryRecordedLineParses) {
    FUZZBALL_REQUIRE_SHARED(shared);
    const auto all = loadAll(shared);
    ASSERT_FALSE(all.empty());
    std::map<std::string, long> total_by_type;
    long total_lines = 0, failures = 0;
    std::ostringstream table;
    table << std::left << std::setw(16) << "scenario" << std::right << std::setw(6) << "logs"
          << std::setw(8) << "lines" << std::setw(8) << "recv" << std::setw(8) << "send"
          << "  message counts\n";
    for (const auto& s : all) {
        std::map<std::string, long> by_type;
        long lines = 0, recv = 0, send = 0;
        for (const auto& [file, log] : s.logs) {
            for (const auto& l : log) {
                ++lines;
                if (l.recv) {
                    ++recv;
                    auto m = parseServerMessage(l.message);
                    if (!m) {
                        if (++failures <= 20) {
                            ADD_FAILURE() << s.name << "/" << file << ":" << l.line_no << ": "
                                          << m.error().describe() << "\n  " << l.message.substr(0, 300);
                        }
                        continue;
                    }
                    const std::string type(messageTypeName(*m));
                    ++by_type[type];
                    // The dispatcher picked the parser the raw head names.
                    EXPECT_EQ(type, rawType(l.message)) << s.name << "/" << file << ":" << l.line_no;
                } else {
                    ++send;
                    auto doc = SexpDocument::parse(l.message);
                    if (!doc || doc->roots().empty()) {
                        if (++failures <= 20) {
                            ADD_FAILURE() << s.name << "/" << file << ":" << l.line_no
                                          << ": command is not an S-expression: "
                                          << (doc ? "empty" : doc.error().describe());
                        }
                        continue;
                    }
                    for (const Sexp& root : doc->roots()) {
                        EXPECT_TRUE(root.isList() && !root.head().empty())
                            << s.name << "/" << file << ":" << l.line_no << ": " << l.message;
                    }
                }
            }
        }
        total_lines += lines;
        table << std::left << std::setw(16) << s.name << std::right << std::setw(6)
              << s.logs.size() << std::setw(8) << lines << std::setw(8) << recv << std::setw(8)
              << send << " ";
        for (const auto& [t, n] : by_type) {
            table << " " << t << "=" << n;
            total_by_type[t] += n;
        }
        table << "\n";
        EXPECT_EQ(lines, recv + send);
    }
    table << "total lines " << total_lines << ":";
    for (const auto& [t, n] : total_by_type) table << " " << t << "=" << n;
    std::cout << table.str() << std::endl;
    EXPECT_EQ(failures, 0);
    // Every message family the recordings hold was seen (a dispatcher regression would
    // show as a missing type).
    for (const char* t : {"init", "server_param", "player_param", "player_type", "see",
                          "sense_body", "hear", "fullstate", "see_global", "ok", "think",
                          "change_player_type", "score", "error"}) {
        EXPECT_GT(total_by_type[t], 0) << t;
    }
}

// ---- see: parsed objects against the raw text -------------------------------------------

struct RawObject {
    std::string name;              // inside the name's parentheses, e.g. `f c t`, `p "TeamR" 1`
    std::vector<double> numbers;   // values after the name
    std::vector<std::string> flags;  // non-numeric atoms after the name (t / k)
};

// Splits `(see T OBJ...)` into its top-level objects by counting parentheses.
std::vector<RawObject> splitObjects(const std::string& m) {
    std::vector<RawObject> out;
    int depth = 0;
    size_t start = 0;
    for (size_t i = 0; i < m.size(); ++i) {
        if (m[i] == '(') {
            if (++depth == 2) start = i;
        } else if (m[i] == ')') {
            if (depth-- == 2) {
                const std::string obj = m.substr(start + 1, i - start - 1);  // `(f c) 1 2`
                const size_t close = obj.find(')');
                RawObject o;
                o.name = obj.substr(1, close - 1);
                std::istringstream rest(obj.substr(close + 1));
                std::string tok;
                while (rest >> tok) {
                    char* end = nullptr;
                    const double v = std::strtod(tok.c_str(), &end);
                    if (*end == '\0') {
                        o.numbers.push_back(v);
                    } else {
                        o.flags.push_back(tok);
                    }
                }
                out.push_back(std::move(o));
            }
        }
    }
    return out;
}

void expectValues(const std::vector<double>& raw, const std::vector<std::optional<double>>& parsed,
                  const std::string& where) {
    size_t k = 0;
    for (const auto& p : parsed) {
        if (!p) continue;
        ASSERT_LT(k, raw.size()) << where;
        EXPECT_EQ(*p, raw[k]) << where << " value " << k;
        ++k;
    }
    EXPECT_EQ(k, raw.size()) << where << ": parsed " << k << " of " << raw.size() << " numbers";
}

TEST(TraceWalk, SeeObjectsMatchRawText) {
    FUZZBALL_REQUIRE_SHARED(shared);
    const auto names = field::landmarks();
    const std::regex player_name(R"re(^p(?: "([^"]*)"(?: (\d+)( goalie)?)?)?$)re");
    long sees = 0, objects = 0, players_named = 0;
    for (const auto& s : loadAll(shared)) {
        for (const auto& [file, log] : s.logs) {
            for (const auto& l : log) {
                if (!l.recv || l.message.rfind("(see ", 0) != 0) continue;
                const std::string where = s.name + "/" + file + ":" + std::to_string(l.line_no);
                auto m = parseServerMessage(l.message);
                ASSERT_TRUE(m) << where << ": " << m.error().describe();
                const auto& see = std::get<msg::SeeMessage>(*m);
                EXPECT_EQ(see.time, std::atoi(l.message.c_str() + 5)) << where;
                const auto raw = splitObjects(l.message);
                ASSERT_EQ(see.objectCount(), raw.size()) << where;
                ++sees;
                objects += static_cast<long>(raw.size());
                size_t li = 0, ci = 0, pi = 0, ni = 0;
                for (const auto& o : raw) {
                    const char k = o.name.empty() ? '?' : o.name[0];
                    if (k == 'f' || k == 'g') {
                        ASSERT_LT(li, see.landmarks.size()) << where;
                        const auto& p = see.landmarks[li++];
                        EXPECT_EQ(names[p.index].name, o.name) << where;
                        expectValues(o.numbers, {p.dist_m, p.dir_deg, p.dist_chg_m, p.dir_chg_deg},
                                     where + " " + o.name);
                    } else if (k == 'F' || k == 'G') {
                        ASSERT_LT(ci, see.close_landmarks.size()) << where;
                        const auto& p = see.close_landmarks[ci++];
                        EXPECT_EQ(p.goal, k == 'G') << where;
                        expectValues(o.numbers, {p.dist_m, p.dir_deg}, where + " " + o.name);
                    } else if (k == 'b' || k == 'B') {
                        ASSERT_TRUE(see.ball) << where;
                        EXPECT_EQ(see.ball->close, k == 'B') << where;
                        expectValues(o.numbers, {see.ball->dist_m, see.ball->dir_deg,
                                                 see.ball->dist_chg_m, see.ball->dir_chg_deg},
                                     where + " ball");
                    } else if (k == 'p' || k == 'P') {
                        ASSERT_LT(pi, see.players.size()) << where;
                        const auto& p = see.players[pi++];
                        EXPECT_EQ(p.close, k == 'P') << where;
                        if (k == 'p') {
                            std::smatch mm;
                            ASSERT_TRUE(std::regex_match(o.name, mm, player_name)) << o.name;
                            EXPECT_EQ(p.team, mm[1].str()) << where;
                            EXPECT_EQ(p.unum, mm[2].matched ? std::stoi(mm[2]) : 0) << where;
                            EXPECT_EQ(p.goalie, mm[3].matched) << where;
                            if (mm[2].matched) ++players_named;
                        }
                        expectValues(o.numbers,
                                     {p.dist_m, p.dir_deg, p.dist_chg_m, p.dir_chg_deg,
                                      p.body_dir_deg, p.head_dir_deg, p.point_dir_deg},
                                     where + " " + o.name);
                        const std::string flag = o.flags.empty() ? "" : o.flags[0];
                        EXPECT_EQ(p.tackling, flag == "t") << where;
                        EXPECT_EQ(p.kicking, flag == "k") << where;
                        EXPECT_LE(o.flags.size(), 1u) << where;
                    } else if (k == 'l') {
                        ASSERT_LT(ni, see.lines.size()) << where;
                        const auto& p = see.lines[ni++];
                        const std::string order = "lrtb";
                        EXPECT_EQ(static_cast<size_t>(p.line), order.find(o.name.back())) << where;
                        expectValues(o.numbers, {p.dist_m, p.dir_deg}, where + " line");
                    } else {
                        ADD_FAILURE() << where << ": raw object " << o.name;
                    }
                }
            }
        }
    }
    std::cout << "see messages " << sees << ", objects " << objects << ", named players "
              << players_named << std::endl;
    EXPECT_GT(sees, 1000);
}

// ---- sense_body: parsed fields against numbers extracted by regular expressions ---------

double num(const std::ssub_match& m) { return std::strtod(m.str().c_str(), nullptr); }

TEST(TraceWalk, SenseBodyMatchesRawText) {
    FUZZBALL_REQUIRE_SHARED(shared);
    const std::regex stamina(R"(\(stamina ([^ )]+) ([^ )]+) ([^ )]+)\))");
    const std::regex speed(R"(\(speed ([^ )]+) ([^ )]+)\))");
    const std::regex head(R"(\(head_angle ([^ )]+)\))");
    const std::regex view(R"(\(view_mode (\w+) (\w+)\))");
    const std::regex counter(R"(\((kick|dash|turn|say|turn_neck|catch|move|change_view|change_focus) (\d+)\))");
    const std::regex arm(R"(\(arm \(movable (\d+)\) \(expires (\d+)\) \(target ([^ )]+) ([^ )]+)\) \(count (\d+)\)\))");
    const std::regex tackle(R"(\(tackle \(expires (\d+)\) \(count (\d+)\)\))");
    const std::regex focus_point(R"(\(focus_point ([^ )]+) ([^ )]+)\))");
    const std::regex focus(R"(\(focus \(target (none|[lr] \d+)\) \(count (\d+)\)\))");
    const std::regex foul(R"(\(foul \(charged (\d+)\) \(card (\w+)\)\))");
    long checked = 0, seen = 0;
    for (const auto& s : loadAll(shared)) {
        for (const auto& [file, log] : s.logs) {
            for (const auto& l : log) {
                if (!l.recv || l.message.rfind("(sense_body ", 0) != 0) continue;
                ++seen;
                const std::string where = s.name + "/" + file + ":" + std::to_string(l.line_no);
                auto m = parseServerMessage(l.message);
                ASSERT_TRUE(m) << where;
                const auto& b = std::get<msg::SenseBodyMessage>(*m);
                const std::string& t = l.message;
                std::smatch mm;
                ASSERT_TRUE(std::regex_search(t, mm, stamina)) << where;
                EXPECT_EQ(b.stamina, num(mm[1])) << where;
                EXPECT_EQ(b.effort, num(mm[2])) << where;
                EXPECT_EQ(b.capacity, num(mm[3])) << where;
                ASSERT_TRUE(std::regex_search(t, mm, speed)) << where;
                EXPECT_EQ(b.speed_m_per_cycle, num(mm[1])) << where;
                EXPECT_EQ(b.speed_dir_deg, num(mm[2])) << where;
                ASSERT_TRUE(std::regex_search(t, mm, head)) << where;
                EXPECT_EQ(b.head_angle_deg, num(mm[1])) << where;
                ASSERT_TRUE(std::regex_search(t, mm, view)) << where;
                EXPECT_EQ(msg::viewQualityText(b.view_quality), mm[1].str()) << where;
                EXPECT_EQ(msg::viewWidthText(b.view_width), mm[2].str()) << where;
                std::map<std::string, int> counts;
                for (auto it = std::sregex_iterator(t.begin(), t.end(), counter);
                     it != std::sregex_iterator(); ++it) {
                    counts[(*it)[1].str()] = std::stoi((*it)[2].str());
                }
                EXPECT_EQ(counts.size(), 9u) << where;
                EXPECT_EQ(b.kick_count, counts["kick"]) << where;
                EXPECT_EQ(b.dash_count, counts["dash"]) << where;
                EXPECT_EQ(b.turn_count, counts["turn"]) << where;
                EXPECT_EQ(b.say_count, counts["say"]) << where;
                EXPECT_EQ(b.turn_neck_count, counts["turn_neck"]) << where;
                EXPECT_EQ(b.catch_count, counts["catch"]) << where;
                EXPECT_EQ(b.move_count, counts["move"]) << where;
                EXPECT_EQ(b.change_view_count, counts["change_view"]) << where;
                EXPECT_EQ(b.change_focus_count, counts["change_focus"]) << where;
                ASSERT_TRUE(std::regex_search(t, mm, arm)) << where;
                EXPECT_EQ(b.arm.movable_cycles, std::stoi(mm[1])) << where;
                EXPECT_EQ(b.arm.expires_cycles, std::stoi(mm[2])) << where;
                EXPECT_EQ(b.arm.target_dist_m, num(mm[3])) << where;
                EXPECT_EQ(b.arm.target_dir_deg, num(mm[4])) << where;
                EXPECT_EQ(b.arm.count, std::stoi(mm[5])) << where;
                ASSERT_TRUE(std::regex_search(t, mm, tackle)) << where;
                EXPECT_EQ(b.tackle_expires_cycles, std::stoi(mm[1])) << where;
                EXPECT_EQ(b.tackle_count, std::stoi(mm[2])) << where;
                ASSERT_TRUE(std::regex_search(t, mm, focus_point)) << where;
                EXPECT_EQ(b.focus_point_dist_m, num(mm[1])) << where;
                EXPECT_EQ(b.focus_point_dir_deg, num(mm[2])) << where;
                ASSERT_TRUE(std::regex_search(t, mm, focus)) << where;
                if (mm[1].str() == "none") {
                    EXPECT_FALSE(b.focus_side) << where;
                } else {
                    ASSERT_TRUE(b.focus_side) << where;
                    EXPECT_EQ(static_cast<char>(*b.focus_side), mm[1].str()[0]) << where;
                    EXPECT_EQ(b.focus_unum, std::stoi(mm[1].str().substr(2))) << where;
                }
                EXPECT_EQ(b.focus_count, std::stoi(mm[2])) << where;
                ASSERT_TRUE(std::regex_search(t, mm, foul)) << where;
                EXPECT_EQ(b.foul_charged_cycles, std::stoi(mm[1])) << where;
                EXPECT_EQ(mm[2].str(), b.card == msg::Card::None     ? "none"
                                       : b.card == msg::Card::Yellow ? "yellow"
                                                                     : "red")
                    << where;
                const bool none = t.find("(collision none)") != std::string::npos;
                EXPECT_EQ(none, !b.collision_ball && !b.collision_player && !b.collision_post);
                EXPECT_EQ(b.time, std::atoi(t.c_str() + 12)) << where;
                ++checked;
            }
        }
    }
    std::cout << "sense_body checked " << checked << " of " << seen << std::endl;
    EXPECT_GT(checked, 1000);
}

// ---- fullstate against truth.jsonl (noise-off scenarios) --------------------------------

std::string fullStateFlags(const msg::FullStatePlayer& p) {
    std::string f;
    if (p.tackling) f += 't';
    if (p.kicking) f += 'k';
    if (p.foul_charged) f += 'f';
    if (p.yellow_card) f += 'y';
    if (p.red_card) f += 'r';
    return f;
}

TEST(TraceWalk, FullStateMatchesTruth) {
    FUZZBALL_REQUIRE_SHARED(shared);
    long compared_players = 0, scenarios = 0;
    for (const auto& dir : test::scenarioDirs(shared)) {
        if (!std::filesystem::exists(dir / "scenario.json")) continue;
        const auto scenario = nlohmann::json::parse(test::readFile(dir / "scenario.json"));
        if (scenario.value("noise", "") != "off" || scenario["truth_player"].is_null()) continue;
        const std::string tp = scenario["truth_player"];
        const auto log_file = dir / ("player_" + tp.substr(0, 1) + "_" + tp.substr(1) + ".log");
        std::vector<msg::FullStateMessage> states;
        for (const auto& l : test::readLog(log_file, nullptr)) {
            if (!l.recv || l.message.rfind("(fullstate ", 0) != 0) continue;
            auto m = parseServerMessage(l.message);
            ASSERT_TRUE(m) << log_file << ":" << l.line_no;
            states.push_back(std::get<msg::FullStateMessage>(std::move(*m)));
        }
        std::vector<nlohmann::json> truth;
        std::istringstream in(test::readFile(dir / "truth.jsonl"));
        for (std::string line; std::getline(in, line);) {
            if (!line.empty()) truth.push_back(nlohmann::json::parse(line));
        }
        // One truth line per step 0..N: the last N+1 fullstates of the truth player.
        ASSERT_GE(states.size(), truth.size()) << dir;
        const size_t offset = states.size() - truth.size();
        const bool truth_left = tp[0] == 'l';
        for (size_t k = 0; k < truth.size(); ++k) {
            const auto& t = truth[k];
            const auto& fs = states[offset + k];
            const std::string where = dir.filename().string() + " step " + std::to_string(k);
            ASSERT_EQ(fs.time, t["time"].get<int>()) << where;
            const std::string side = fs.play_mode == PlayMode::FreeKick_L ? "l" : "r";
            const std::string pm = fs.goalie_catch_ball ? "goalie_catch_ball_" + side
                                                        : std::string(playModeName(fs.play_mode));
            EXPECT_EQ(pm, t["playmode"].get<std::string>()) << where;
            EXPECT_EQ(truth_left ? fs.score_our : fs.score_their, t["score"][0].get<int>());
            EXPECT_EQ(truth_left ? fs.score_their : fs.score_our, t["score"][1].get<int>());
            EXPECT_DOUBLE_EQ(fs.ball.x_m, t["ball"]["x"].get<double>()) << where;
            EXPECT_DOUBLE_EQ(fs.ball.y_m, t["ball"]["y"].get<double>()) << where;
            EXPECT_DOUBLE_EQ(fs.ball.vx_m_per_cycle, t["ball"]["vx"].get<double>()) << where;
            EXPECT_DOUBLE_EQ(fs.ball.vy_m_per_cycle, t["ball"]["vy"].get<double>()) << where;
            ASSERT_EQ(fs.players.size(), t["players"].size()) << where;
            for (size_t i = 0; i < fs.players.size(); ++i) {
                const auto& p = fs.players[i];
                const auto& q = t["players"][i];
                const std::string w = where + " player " + std::to_string(i);
                EXPECT_EQ(std::string(msg::sideText(p.side)), q["side"].get<std::string>()) << w;
                EXPECT_EQ(p.unum, q["unum"].get<int>()) << w;
                EXPECT_EQ(p.goalie, q["goalie"].get<bool>()) << w;
                EXPECT_EQ(p.type, q["type"].get<int>()) << w;
                EXPECT_DOUBLE_EQ(p.x_m, q["x"].get<double>()) << w;
                EXPECT_DOUBLE_EQ(p.y_m, q["y"].get<double>()) << w;
                EXPECT_DOUBLE_EQ(p.vx_m_per_cycle, q["vx"].get<double>()) << w;
                EXPECT_DOUBLE_EQ(p.vy_m_per_cycle, q["vy"].get<double>()) << w;
                EXPECT_DOUBLE_EQ(p.body_deg, q["body"].get<double>()) << w;
                EXPECT_DOUBLE_EQ(p.neck_deg, q["neck"].get<double>()) << w;
                EXPECT_DOUBLE_EQ(p.stamina, q["stamina"].get<double>()) << w;
                EXPECT_DOUBLE_EQ(p.effort, q["effort"].get<double>()) << w;
                EXPECT_DOUBLE_EQ(p.recovery, q["recovery"].get<double>()) << w;
                ASSERT_TRUE(p.capacity && p.focus_point_dist_m && p.focus_point_dir_deg) << w;
                EXPECT_DOUBLE_EQ(*p.capacity, q["capacity"].get<double>()) << w;
                EXPECT_DOUBLE_EQ(*p.focus_point_dist_m, q["focus_dist"].get<double>()) << w;
                EXPECT_DOUBLE_EQ(*p.focus_point_dir_deg, q["focus_dir"].get<double>()) << w;
                if (q["pointto"].is_null()) {
                    EXPECT_FALSE(p.arm_dist_m) << w;
                } else {
                    ASSERT_TRUE(p.arm_dist_m && p.arm_dir_rad) << w;
                    EXPECT_DOUBLE_EQ(*p.arm_dist_m, q["pointto"][0].get<double>()) << w;
                    EXPECT_DOUBLE_EQ(*p.arm_dir_rad, q["pointto"][1].get<double>()) << w;
                }
                EXPECT_EQ(fullStateFlags(p), q["flags"].get<std::string>()) << w;
                ++compared_players;
            }
        }
        ++scenarios;
    }
    std::cout << "fullstate vs truth: " << scenarios << " scenarios, " << compared_players
              << " player states" << std::endl;
    EXPECT_GE(scenarios, 8);
}

}  // namespace
}  // namespace fuzzball::core
