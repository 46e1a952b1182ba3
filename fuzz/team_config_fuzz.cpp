// libFuzzer target for the YAML team configuration reader (agent/team_config.hpp and
// agent/yaml_reader.hpp): the input is written as team.yaml beside a copy of the shipped
// formation.yaml and loaded with loadTeamConfig. Invariants: no crash, no exception leaves
// the reader, every error line names one of the two files, and an accepted configuration
// has its values inside the documented ranges.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "agent/team_config.hpp"

namespace {

namespace fs = std::filesystem;

void check(bool ok) {
    if (!ok) __builtin_trap();
}

// One folder per fuzzing process, with the shipped formation.yaml in it.
const fs::path& folder() {
    static const fs::path dir = [] {
        std::string tmpl = (fs::temp_directory_path() / "fuzzball_cfg_fuzz_XXXXXX").string();
        if (!::mkdtemp(tmpl.data())) std::abort();
        fs::copy_file(FUZZBALL_SOURCE_DIR "/config/formation.yaml", fs::path(tmpl) / "formation.yaml");
        return fs::path(tmpl);
    }();
    return dir;
}

// The reader follows `formation:` to any path; keep it away from device and kernel files
// (a read of /dev/zero never ends) and from escapes that could spell one.
bool safeInput(std::string_view text) {
    for (std::string_view bad : {"dev", "proc", "sys", "\\", "%", "fd/"})
        if (text.find(bad) != std::string_view::npos) return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    if (!safeInput(text)) return 0;
    const fs::path team = folder() / "team.yaml";
    std::ofstream(team, std::ios::binary | std::ios::trunc).write(text.data(), static_cast<std::streamsize>(size));
    const std::string team_path = team.string();
    auto c = fuzzball::agent::loadTeamConfig(team_path);  // must not throw
    if (!c) {
        // "FILE: key.path: message", one per line; FILE is team.yaml or the formation file.
        std::istringstream lines(c.error().message);
        std::string line;
        int n = 0;
        while (std::getline(lines, line)) {
            ++n;
            const std::string file = line.substr(0, line.find(": "));
            check(line.find(": ") != std::string::npos && !file.empty());
            check(file == team_path || file.find('/') != std::string::npos);
        }
        check(n > 0);
        return 0;
    }
    check(c->server_wait_seconds >= 1 && c->server_wait_seconds <= 3600);
    check(c->see_wait_ms >= 0 && c->see_wait_ms <= 90);
    check(c->set_plays.taker_wait_cycles < c->set_plays.taker_timeout_cycles);
    check(c->baseline.options.pass_min_m < c->baseline.options.pass_max_m);
    return 0;
}
