// The `fuzzball-wss merge` command as a function, so tests can run it in-process:
// validate every input first, then write every output, or write nothing.
#pragma once

#include <iosfwd>
#include <string>

#include "learning/wss.hpp"

namespace fuzzball::learning {

struct WssMergeOptions {
    std::string inDir;
    std::string outDir;
    WssWeighting weighting = WssWeighting::LearningFromAll;
    bool mergePi = false;
};

// Reads every *.yaml in inDir, merges, writes one file per input into outDir (created
// if missing). When outDir is inDir the originals are kept as *.yaml.bak. Prints the
// weight table to out and errors to err. Returns 0 on success, 1 on any error (and
// then nothing has been written).
int runWssMerge(const WssMergeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fuzzball::learning
