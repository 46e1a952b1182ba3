// fuzzball-wm-replay: replays a recorded player log through the world model and prints its
// estimate of every cycle as one JSON object per line (after the cycle's sensing phase, i.e.
// at each `(think)`; for logs without think: at each new sense_body time).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "worldmodel/trace_replay.hpp"
#include "worldmodel/world_model.hpp"

namespace {

double round4(double v) { return std::round(v * 1e4) / 1e4; }

nlohmann::json estimate(const fuzzball::wm::WorldModel& wm, int max_age, bool all_cycles) {
    using nlohmann::json;
    json j;
    j["time"] = wm.time();
    j["playmode"] = std::string(fuzzball::core::playModeName(wm.playMode()));
    const auto& me = wm.self();
    j["self"] = {{"x", round4(me.pos.x())}, {"y", round4(me.pos.y())},
                 {"body", round4(fuzzball::core::rad2deg(me.body_rad))},
                 {"neck", round4(fuzzball::core::rad2deg(me.neck_rad))},
                 {"vx", round4(me.vel.x())}, {"vy", round4(me.vel.y())},
                 {"sigma", round4(me.pos_sigma_m)}};
    const auto& b = wm.ball();
    if (b.known) {
        j["ball"] = {{"x", round4(b.pos.x())}, {"y", round4(b.pos.y())}, {"vx", round4(b.vel.x())},
                     {"vy", round4(b.vel.y())}, {"age", b.pos_age_cycles}, {"sigma", round4(b.pos_sigma_m)}};
    } else {
        j["ball"] = nullptr;
    }
    json players = json::array();
    for (const auto& p : wm.players()) {
        if (p.age_cycles > max_age || p.pos_sigma_m >= fuzzball::wm::PlayerTracker::kMaxSigma) continue;
        json pj;
        pj["side"] = p.side ? std::string(1, static_cast<char>(*p.side)) : std::string();
        pj["unum"] = p.unum == 0 ? json(nullptr) : json(p.unum);
        pj["x"] = round4(p.pos.x());
        pj["y"] = round4(p.pos.y());
        pj["age"] = p.age_cycles;
        pj["sigma"] = round4(p.pos_sigma_m);
        if (p.goalie) pj["goalie"] = true;
        players.push_back(pj);
    }
    j["players"] = players;
    (void)all_cycles;
    return j;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Replay a recorded rcssserver player log (CYCLE<TAB>RECV|SEND<TAB>message) through "
                 "the Fuzzball world model; prints one JSON line per cycle."};
    std::string path;
    std::string team;
    int max_age = 30;
    bool every_think = false;
    app.add_option("PLAYER_LOG", path, "player log, e.g. ../shared/rcss-traces/noisy_long/player_l_2.log")
        ->required();
    app.add_option("--team", team, "our team name (default: from the log's (init NAME ...))");
    app.add_option("--max-age", max_age, "list players seen within this many cycles")->capture_default_str();
    app.add_flag("--every-think", every_think,
                 "print at every (think), also repeated ones of the same time (before kick-off)");
    CLI11_PARSE(app, argc, argv);

    std::ifstream in(path);
    if (!in) {
        std::cerr << "fuzzball-wm-replay: cannot open " << path << "\n";
        return 1;
    }
    fuzzball::wm::WorldModel wm;
    if (!team.empty()) wm.setTeamName(team);
    fuzzball::wm::TraceReplayer replay(wm);
    std::string line;
    int last_printed = -1;
    bool any_think = false;
    while (std::getline(in, line)) {
        if (replay.feed(line)) {
            any_think = true;
            if (every_think || wm.time() != last_printed) {
                std::cout << estimate(wm, max_age, every_think).dump() << "\n";
                last_printed = wm.time();
            }
        }
    }
    if (!any_think && wm.time() >= 0) std::cout << estimate(wm, max_age, false).dump() << "\n";
    if (replay.rejectedMessages() > 0) {
        std::cerr << "fuzzball-wm-replay: " << replay.rejectedMessages()
                  << " messages could not be parsed; last: " << replay.lastError() << "\n";
    }
    return 0;
}
