// See config_search.hpp.
#include "agent/config_search.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fuzzball::agent {

namespace fs = std::filesystem;

namespace {

std::string envOrEmpty(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

// The XDG base-directory rule: an unset, empty or relative XDG_CONFIG_HOME means $HOME/.config.
fs::path userConfigBase(const ConfigSearchInputs& in) {
    const fs::path xdg(in.xdg_config_home);
    if (!xdg.empty() && xdg.is_absolute()) return xdg;
    if (in.home.empty()) return {};
    return fs::path(in.home) / ".config";
}

// A build tree has BUILD/fuzzball-source-dir (written by CMake), the programs in BUILD/bin.
fs::path sourceTreeOf(const fs::path& exe) {
    std::ifstream marker(exe.parent_path().parent_path() / "fuzzball-source-dir");
    std::string line;
    if (!marker || !std::getline(marker, line) || line.empty()) return {};
    return fs::path(line);
}

}  // namespace

ConfigSearchInputs configSearchInputs(std::string given) {
    ConfigSearchInputs in;
    in.given = std::move(given);
    in.xdg_config_home = envOrEmpty("XDG_CONFIG_HOME");
    in.home = envOrEmpty("HOME");
    std::error_code ec;
    in.exe = fs::canonical("/proc/self/exe", ec);
    if (ec) in.exe.clear();
    return in;
}

std::vector<ConfigPlace> configPlaces(const ConfigSearchInputs& in) {
    std::vector<ConfigPlace> places;
    const fs::path user = userConfigBase(in);
    if (!user.empty()) places.push_back({user / "fuzzball" / "team.yaml", "user, XDG_CONFIG_HOME"});
    if (!in.exe.empty()) {
        // Installed: P/bin/PROGRAM beside P/share/fuzzball.
        const fs::path share = in.exe.parent_path().parent_path() / "share" / "fuzzball" / "config";
        places.push_back({share.lexically_normal() / "team.yaml", "installed"});
        const fs::path src = sourceTreeOf(in.exe);
        if (!src.empty()) places.push_back({src / "config" / "team.yaml", "source tree"});
    }
    return places;
}

core::Result<std::string> findTeamConfig(const ConfigSearchInputs& in) {
    std::error_code ec;
    if (!in.given.empty()) {
        if (!fs::is_regular_file(in.given, ec)) {
            return core::makeError("config file '" + in.given + "' (--config) not found");
        }
        return fs::weakly_canonical(fs::absolute(in.given, ec), ec).string();
    }
    const auto places = configPlaces(in);
    for (const auto& p : places) {
        if (fs::is_regular_file(p.file, ec)) return fs::weakly_canonical(p.file, ec).string();
    }
    std::ostringstream msg;
    msg << "no team configuration found; searched, in order:\n  --config FILE (not given)";
    for (const auto& p : places) msg << "\n  " << p.file.string() << " (" << p.origin << ")";
    msg << "\npass --config FILE, or put a team.yaml in the first of these places";
    return core::makeError(msg.str());
}

}  // namespace fuzzball::agent
