// Where the players' team configuration (team.yaml, with formation.yaml and learning.yaml
// next to it) comes from. The one implementation of the search order; the scripts ask the
// player for it (fuzzball-player --which-config / --config-places) instead of repeating it.
// Order: --config FILE; $XDG_CONFIG_HOME/fuzzball (XDG default ~/.config); the installed
// share folder (EXE/../share/fuzzball/config); the source tree's config/ when the program
// runs from a build tree (BUILD/fuzzball-source-dir names the source tree).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace fuzzball::agent {

// What the search depends on, so that a test can give its own.
struct ConfigSearchInputs {
    std::string given;             // --config FILE, "" if none
    std::string xdg_config_home;   // $XDG_CONFIG_HOME, "" if unset
    std::string home;              // $HOME, "" if unset
    std::filesystem::path exe;     // the running program (resolved), empty if unknown
};

// One place searched: the team.yaml there and where it comes from ("XDG_CONFIG_HOME", ...).
struct ConfigPlace {
    std::filesystem::path file;
    std::string origin;
};

// The inputs of this process: the environment and /proc/self/exe.
ConfigSearchInputs configSearchInputs(std::string given);

// The places searched without --config, in order (a place whose base is unknown is left out).
std::vector<ConfigPlace> configPlaces(const ConfigSearchInputs& in);

// The team.yaml to use (absolute, links resolved), or an error naming every place searched.
// A --config file that does not exist is an error: it never falls back to the others.
core::Result<std::string> findTeamConfig(const ConfigSearchInputs& in);

}  // namespace fuzzball::agent
