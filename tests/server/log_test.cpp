// Game and text logs (reference 7.2, 7.3): the writer's records have the structure of the
// recorded rcssserver 19 game.rcg files (header keys and their order, record kinds and their
// order, show fields); ULG5, JSON and gzip variants; record_messages; reproducible games.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/rcg/rcg_reader.hpp"
#include "core/sexp.hpp"
#include "tests/core/shared_data.hpp"
#include "tests/server/scripted_match.hpp"

namespace fuzzball::server {
namespace {

namespace fs = std::filesystem;

using testing::freshDir;
using testing::loggedGame;

SimulationOptions shortGame(const fs::path& dir, unsigned seed) {
    SimulationOptions o = loggedGame(dir, seed);
    o.start_time = 1700000000;
    o.sp.kick_off_wait = 5;
    o.sp.half_time = 5;  // 50-cycle halves
    o.sp.text_logging = true;
    o.sp.game_log_fixed = true;
    o.sp.text_log_fixed = true;
    o.sp.game_log_fixed_name = "game";
    o.sp.text_log_fixed_name = "game";
    return o;
}

// Plays a short game; returns the path of its game log.
std::string play(const SimulationOptions& o) {
    testing::ScriptedMatch match(o, "TeamL", "TeamR");
    match.play(5000);
    EXPECT_TRUE(match.sim().gameOver());
    match.sim().finish();
    return match.sim().gameLogPath();
}

std::vector<std::string> readLines(const std::string& path) {
    std::vector<std::string> lines;
    gzFile f = gzopen(path.c_str(), "rb");  // reads plain files too
    if (!f) return lines;
    std::string all;
    char buf[65536];
    int n;
    while ((n = gzread(f, buf, sizeof buf)) > 0) all.append(buf, static_cast<size_t>(n));
    gzclose(f);
    std::istringstream in(all);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
}

std::string head(const std::string& line) {
    const size_t end = line.find_first_of(" )", 1);
    return line.substr(1, end - 1);
}

// Keys of `(NAME (k v)(k v)...)` in order.
std::vector<std::string> keys(const std::string& line) {
    std::vector<std::string> out;
    auto doc = core::SexpDocument::parse(line);
    if (!doc || doc->roots().empty()) return out;
    const core::Sexp root = doc->roots()[0];
    for (size_t i = 1; i < root.size(); ++i) out.emplace_back(root[i].head());
    return out;
}

// The shape of every player of a show line: number of plain fields, then the sub-list
// heads with their sizes, e.g. "8|v2|fp2|s4|c12".
std::vector<std::string> showShapes(const std::string& line) {
    std::vector<std::string> out;
    auto doc = core::SexpDocument::parse(line);
    if (!doc || doc->roots().empty()) return out;
    const core::Sexp root = doc->roots()[0];
    for (size_t i = 3; i < root.size(); ++i) {
        const core::Sexp p = root[i];
        int plain = 0;
        std::string shape;
        for (size_t k = 1; k < p.size(); ++k) {
            if (p[k].isList()) shape += "|" + std::string(p[k].head()) + std::to_string(p[k].size() - 1);
            else ++plain;
        }
        out.push_back(std::to_string(plain) + shape);
    }
    return out;
}

TEST(log_Rcg, StructureMatchesTheRecordings) {
    FUZZBALL_REQUIRE_SHARED(shared_dir);
    const fs::path shared = shared_dir / "rcss-traces";
    const fs::path dir = freshDir("log_structure");
    const auto ours = readLines(play(shortGame(dir, 5)));
    ASSERT_GT(ours.size(), 25u);
    int compared = 0;
    for (const auto& e : fs::directory_iterator(shared)) {
        const fs::path rec = e.path() / "game.rcg";
        if (!fs::exists(rec)) continue;
        const auto theirs = readLines(rec.string());
        ASSERT_GT(theirs.size(), 24u) << rec;
        SCOPED_TRACE(rec.string());
        EXPECT_EQ(ours[0], theirs[0]);  // ULG6
        for (size_t i = 1; i <= 20; ++i) {
            EXPECT_EQ(head(ours[i]), head(theirs[i])) << "header line " << i;
            EXPECT_EQ(keys(ours[i]), keys(theirs[i])) << "header line " << i;
        }
        // Body: playmode, team, show first; every show has 22 players whose shapes occur in
        // the recording; the end is the result message and a team line.
        EXPECT_EQ(head(ours[21]), "playmode");
        EXPECT_EQ(head(theirs[21]), "playmode");
        EXPECT_EQ(head(ours[22]), head(theirs[22]));
        EXPECT_EQ(head(ours[23]), head(theirs[23]));
        EXPECT_EQ(head(ours[ours.size() - 2]), head(theirs[theirs.size() - 2]));
        EXPECT_EQ(head(ours.back()), head(theirs.back()));
        EXPECT_NE(ours[ours.size() - 2].find("\"(result "), std::string::npos);
        std::set<std::string> their_shapes, their_kinds, our_kinds;
        for (size_t i = 21; i < theirs.size(); ++i) {
            their_kinds.insert(head(theirs[i]));
            if (head(theirs[i]) == "show")
                for (const auto& s : showShapes(theirs[i])) their_shapes.insert(s);
        }
        for (size_t i = 21; i < ours.size(); ++i) {
            our_kinds.insert(head(ours[i]));
            if (head(ours[i]) != "show") continue;
            const auto shapes = showShapes(ours[i]);
            ASSERT_EQ(shapes.size(), 22u);
            for (const auto& s : shapes) EXPECT_TRUE(their_shapes.count(s)) << "shape " << s << " in " << ours[i].substr(0, 60);
        }
        EXPECT_EQ(our_kinds, their_kinds);
        ++compared;
    }
    EXPECT_GE(compared, 8);
    fs::remove_all(dir);
}

TEST(log_Rcg, Ulg5HasMonitorV4Players) {
    const fs::path dir = freshDir("log_ulg5");
    SimulationOptions o = shortGame(dir, 5);
    o.sp.game_log_version = 5;
    const std::string path = play(o);
    const auto lines = readLines(path);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines[0], "ULG5");
    auto log = core::rcg::readGameLogFile(path);
    ASSERT_TRUE(log) << log.error().message;
    EXPECT_EQ(log->version, 5);
    ASSERT_FALSE(log->shows.empty());
    for (const auto& p : log->shows.back().players) {
        EXPECT_EQ(p.count_size, 11);
        EXPECT_FALSE(p.focus_point_dist_m.has_value());
    }
    fs::remove_all(dir);
}

TEST(log_Rcg, JsonIsOneArrayWithOneElementPerLine) {
    const fs::path dir = freshDir("log_json");
    SimulationOptions o = shortGame(dir, 5);
    o.sp.game_log_version = -1;
    o.sp.record_messages = true;
    const std::string path = play(o);
    const auto lines = readLines(path);
    ASSERT_GT(lines.size(), 30u);
    EXPECT_EQ(lines.front(), "[");
    EXPECT_EQ(lines.back(), "]");
    std::ifstream in(path);
    const nlohmann::json doc = nlohmann::json::parse(in);
    ASSERT_TRUE(doc.is_array());
    ASSERT_EQ(doc.size(), lines.size() - 2);  // one element per line
    EXPECT_EQ(doc[0]["version"], "19.0.0");
    EXPECT_TRUE(doc[1].contains("timestamp"));
    EXPECT_TRUE(doc[2]["server_param"]["auto_mode"].is_boolean());
    EXPECT_EQ(doc[2]["server_param"]["audio_cut_dist"], 50);
    EXPECT_TRUE(doc[3].contains("player_param"));
    for (int i = 4; i < 22; ++i) EXPECT_EQ(doc[i]["player_type"]["id"], i - 4);
    int shows = 0, msgs = 0;
    for (const auto& e : doc) {
        if (e.contains("show")) {
            ++shows;
            ASSERT_EQ(e["show"]["players"].size(), 22u);
            const auto& p = e["show"]["players"][0];
            for (const char* k : {"side", "unum", "type", "state", "x", "y", "vx", "vy", "body", "neck", "vq",
                                  "vw", "stamina", "effort", "recovery", "capacity", "kick", "change_focus"})
                EXPECT_TRUE(p.contains(k)) << k;
        }
        if (e.contains("msg")) ++msgs;
    }
    EXPECT_GT(shows, 90);
    EXPECT_GT(msgs, 2);  // referee calls with record_messages, and the result
    EXPECT_EQ(doc.back()["team"]["l"]["name"], "TeamL");
    fs::remove_all(dir);
}

TEST(log_Rcg, CompressedLogsAndRenaming) {
    const fs::path dir = freshDir("log_gzip");
    SimulationOptions o = shortGame(dir, 5);
    o.sp.game_log_fixed = false;
    o.sp.text_log_fixed = false;
    o.sp.game_log_dated = false;
    o.sp.text_log_dated = false;
    o.sp.game_log_compression = 6;
    o.sp.text_log_compression = 6;
    o.sp.nr_extra_halfs = 0;  // a level game ends at time over: no penalty score in the name
    o.sp.penalty_shoot_outs = false;
    std::string path, text;
    {
        testing::ScriptedMatch match(o, "TeamL", "TeamR");
        match.play(50);
        EXPECT_EQ(match.sim().gameLogPath(), (dir / "incomplete.rcg.gz").string());
        EXPECT_TRUE(fs::exists(dir / "incomplete.rcl.gz"));
        match.play(5000);
        match.sim().finish();
        path = match.sim().gameLogPath();
        text = match.sim().textLogPath();
        const World& w = match.sim().world();
        const std::string result = "TeamL_" + std::to_string(w.teams[0].score) + "-vs-TeamR_" +
                                   std::to_string(w.teams[1].score);
        EXPECT_EQ(path, (dir / (result + ".rcg.gz")).string());
        EXPECT_EQ(text, (dir / (result + ".rcl.gz")).string());
    }
    EXPECT_FALSE(fs::exists(dir / "incomplete.rcg.gz"));
    const auto lines = readLines(path);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines[0], "ULG6");
    std::string all;
    for (const auto& l : lines) all += l + "\n";
    auto log = core::rcg::readGameLog(all);
    ASSERT_TRUE(log) << log.error().message;
    EXPECT_GT(log->shows.size(), 90u);
    const auto rcl = readLines(text);
    ASSERT_FALSE(rcl.empty());
    EXPECT_NE(rcl[0].find("\tRecv TeamL_1: (init TeamL (version 19) (goalie))"), std::string::npos) << rcl[0];
    fs::remove_all(dir);
}

TEST(log_Rcg, RecordMessagesPutsRefereeCallsIntoTheGameLog) {
    const fs::path dir = freshDir("log_record");
    SimulationOptions o = shortGame(dir, 5);
    o.sp.record_messages = true;
    const auto lines = readLines(play(o));
    bool kick_off = false, recv = false;
    for (const auto& l : lines) {
        if (l.rfind("(msg ", 0) == 0 && l.find(" 1 \"(referee kick_off_l)\")") != std::string::npos) kick_off = true;
        if (l.rfind("(msg ", 0) == 0 && l.find(" 2 \"Recv TeamL_") != std::string::npos) recv = true;
    }
    EXPECT_TRUE(kick_off);
    EXPECT_TRUE(recv);
    fs::remove_all(dir);
}

// --seed N and the same client inputs: the same game, byte for byte (the start time only
// names the files; it is fixed here).
TEST(game_Determinism, SameSeedSameGameLog) {
    // The same directory for all three: game_log_dir is part of the logged parameters.
    const fs::path a = freshDir("det"), b = a, c = a;
    SimulationOptions oa = shortGame(a, 77), ob = shortGame(b, 77), oc = shortGame(c, 78);
    for (auto* o : {&oa, &ob, &oc}) o->pp.random_seed = -1;  // player types from the seed too
    const auto la = readLines(play(oa));
    const auto ta = readLines((a / "game.rcl").string());
    const auto lb = readLines(play(ob));
    const auto tb = readLines((b / "game.rcl").string());
    const auto lc = readLines(play(oc));
    ASSERT_GT(la.size(), 100u);
    EXPECT_TRUE(la == lb) << "two games with seed 77 differ";
    for (size_t i = 0; i < std::min(la.size(), lb.size()); ++i)
        if (la[i] != lb[i]) {
            ADD_FAILURE() << "first difference at line " << i << ":\n" << la[i].substr(0, 300) << "\n" << lb[i].substr(0, 300);
            break;
        }
    EXPECT_FALSE(la == lc) << "seeds 77 and 78 gave the same game";
    EXPECT_TRUE(ta == tb);
    fs::remove_all(a);
}

}  // namespace
}  // namespace fuzzball::server
