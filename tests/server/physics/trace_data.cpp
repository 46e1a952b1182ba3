// Loader of the recorded scenarios (see trace_data.hpp).
#include "tests/server/physics/trace_data.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/sexp.hpp"
#include "tests/core/shared_data.hpp"

namespace fuzzball::server::physics::testing {

namespace fs = std::filesystem;

std::optional<std::string> tracesDir() {
    const auto shared = fuzzball::test::sharedDir();
    if (!shared) return std::nullopt;
    return (*shared / "rcss-traces").string();
}

std::optional<InitBurst> readInitBurst(const std::string& log_path, std::string* error) {
    std::ifstream in(log_path);
    if (!in) {
        *error = "cannot open " + log_path;
        return std::nullopt;
    }
    InitBurst burst;
    bool have_sp = false, have_pp = false;
    std::string line;
    while (std::getline(in, line)) {
        const size_t t1 = line.find('\t');
        const size_t t2 = t1 == std::string::npos ? t1 : line.find('\t', t1 + 1);
        if (t2 == std::string::npos || line.compare(t1 + 1, 4, "RECV") != 0) continue;
        const std::string msg = line.substr(t2 + 1);
        const bool is_sp = msg.rfind("(server_param ", 0) == 0;
        const bool is_pp = msg.rfind("(player_param ", 0) == 0;
        const bool is_pt = msg.rfind("(player_type ", 0) == 0;
        if (!is_sp && !is_pp && !is_pt) continue;
        if (is_pt) {
            burst.player_type_lines.push_back(msg);
            continue;
        }
        auto doc = core::SexpDocument::parse(msg);
        if (!doc) {
            *error = log_path + ": " + doc.error().describe();
            return std::nullopt;
        }
        const core::Sexp root = doc->roots().front();
        if (is_sp && !have_sp) {
            auto sp = core::parseServerParams(root);
            if (!sp) {
                *error = log_path + ": " + sp.error().describe();
                return std::nullopt;
            }
            burst.sp = *sp;
            have_sp = true;
        } else if (is_pp && !have_pp) {
            auto pp = core::parsePlayerParams(root);
            if (!pp) {
                *error = log_path + ": " + pp.error().describe();
                return std::nullopt;
            }
            burst.pp = *pp;
            have_pp = true;
        }
    }
    if (!have_sp || !have_pp) {
        *error = log_path + ": no server_param / player_param line";
        return std::nullopt;
    }
    return burst;
}

const TruthPlayer* TruthStep::find(char side, int unum) const {
    for (const auto& p : players) {
        if (p.side == side && p.unum == unum) return &p;
    }
    return nullptr;
}

const std::vector<std::string>* Scenario::commandsOf(const std::string& id, int step) const {
    auto it = commands.find(id);
    if (it == commands.end()) return nullptr;
    auto jt = it->second.find(step);
    return jt == it->second.end() ? nullptr : &jt->second;
}

namespace {

using nlohmann::json;

bool readScenario(const std::string& path, Scenario& s, std::string* error) {
    std::ifstream in(path);
    if (!in) {
        *error = "cannot open " + path;
        return false;
    }
    json j = json::parse(in, nullptr, false);
    if (j.is_discarded()) {
        *error = path + ": not valid JSON";
        return false;
    }
    s.name = j.value("name", "");
    s.noise = j.value("noise", "");
    s.steps = j.value("steps", 0);
    if (j.contains("teams")) {
        for (auto& [k, v] : j["teams"].items()) s.team_names[k] = v.get<std::string>();
    }
    for (const auto& p : j["players"]) {
        ScenarioPlayer sp;
        sp.id = p.value("id", "");
        sp.side = p.value("side", "l")[0];
        sp.unum = p.value("unum", 0);
        sp.goalie = p.value("goalie", false);
        s.players.push_back(sp);
    }
    if (j.contains("start")) {
        for (const auto& c : j["start"]) s.start.push_back(c.get<std::string>());
    }
    for (auto& [id, per_step] : j["commands"].items()) {
        for (auto& [k, list] : per_step.items()) {
            auto& out = s.commands[id][std::stoi(k)];
            for (const auto& c : list) out.push_back(c.get<std::string>());
        }
    }
    return true;
}

bool readTruth(const std::string& path, std::vector<TruthStep>& truth, std::string* error) {
    std::ifstream in(path);
    if (!in) {
        *error = "cannot open " + path;
        return false;
    }
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        json j = json::parse(line, nullptr, false);
        if (j.is_discarded()) {
            *error = path + ": bad line";
            return false;
        }
        TruthStep t;
        t.step = j.value("step", 0);
        t.time = j.value("time", 0);
        t.playmode = j.value("playmode", "");
        const auto& b = j["ball"];
        t.ball = TruthBall{b["x"], b["y"], b["vx"], b["vy"]};
        for (const auto& p : j["players"]) {
            TruthPlayer tp;
            tp.side = p["side"].get<std::string>()[0];
            tp.unum = p["unum"];
            tp.goalie = p.value("goalie", false);
            tp.type = p.value("type", 0);
            tp.x = p["x"];
            tp.y = p["y"];
            tp.vx = p["vx"];
            tp.vy = p["vy"];
            tp.body = p["body"];
            tp.neck = p["neck"];
            tp.stamina = p["stamina"];
            tp.effort = p["effort"];
            tp.recovery = p["recovery"];
            tp.capacity = p["capacity"];
            tp.flags = p.value("flags", "");
            t.players.push_back(tp);
        }
        if (t.step < static_cast<int>(truth.size())) {
            *error = path + ": steps out of order at " + std::to_string(t.step);
            return false;
        }
        // The rcg-based truth of the noisy scenarios starts at step 1: pad the gap.
        while (static_cast<int>(truth.size()) < t.step) {
            TruthStep missing;
            missing.step = static_cast<int>(truth.size());
            missing.present = false;
            truth.push_back(missing);
        }
        truth.push_back(std::move(t));
    }
    return true;
}

}  // namespace

std::optional<Recording> loadRecording(const std::string& scenario_dir, std::string* error) {
    Recording r;
    r.dir = scenario_dir;
    if (!readScenario(scenario_dir + "/scenario.json", r.scenario, error)) return std::nullopt;
    if (!readTruth(scenario_dir + "/truth.jsonl", r.truth, error)) return std::nullopt;
    if (r.scenario.players.empty()) {
        *error = scenario_dir + ": no players";
        return std::nullopt;
    }
    const ScenarioPlayer& first = r.scenario.players.front();
    const std::string log = scenario_dir + "/player_" + std::string(1, first.side) + "_" +
                            std::to_string(first.unum) + ".log";
    auto init = readInitBurst(log, error);
    if (!init) return std::nullopt;
    r.init = std::move(*init);
    return r;
}

}  // namespace fuzzball::server::physics::testing
