// libFuzzer target for the YAML team configuration reader (agent/team_config.hpp and
// agent/yaml_reader.hpp): the input is read as team.yaml from memory by readTeamConfig, the
// part of loadTeamConfig that reads team.yaml (loadTeamConfig opens the file and hands its
// stream to it, then reads the formation file named). Invariants: no crash, no exception
// leaves the reader, every error line names team.yaml, and an accepted configuration has its
// values inside the documented ranges.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "agent/team_config.hpp"

namespace {

void check(bool ok) {
    if (!ok) __builtin_trap();
}

const std::string kPath = "fuzz/team.yaml";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    auto c = fuzzball::agent::readTeamConfig(in, kPath);  // must not throw
    if (!c) {
        // "FILE: key.path: message" or "FILE: line N: ...", one per line.
        std::istringstream lines(c.error().message);
        std::string line;
        int n = 0;
        while (std::getline(lines, line)) {
            ++n;
            check(line.rfind(kPath + ": ", 0) == 0);
        }
        check(n > 0);
        return 0;
    }
    check(c->file == kPath);
    check(!c->formation_file.empty());
    check(c->server_wait_seconds >= 1 && c->server_wait_seconds <= 3600);
    check(c->see_wait_ms >= 0 && c->see_wait_ms <= 90);
    check(c->set_plays.taker_wait_cycles < c->set_plays.taker_timeout_cycles);
    check(c->baseline.options.pass_min_m < c->baseline.options.pass_max_m);
    return 0;
}
