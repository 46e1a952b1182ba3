// fuzzball-wss: offline weighted strategy sharing between the agents' vector files.
#include <CLI/CLI.hpp>

#include <iostream>

#include "learning/wss_tool.hpp"

int main(int argc, char** argv) {
    using namespace fuzzball::learning;
    CLI::App app{"Fuzzball weighted strategy sharing (WSS) of saved fuzzy-state vectors"};
    app.require_subcommand(1);
    auto* merge = app.add_subcommand(
        "merge",
        "Merge the q-vectors of every *.yaml vector file in --in by 'learning from all' "
        "(W_j = |total_reward_j| / sum |total_reward|) and write one file per agent to --out. "
        "Writes nothing if any input is invalid or the inputs disagree.");
    WssMergeOptions options;
    std::string weights = "lfa";
    merge->add_option("--in", options.inDir, "Folder with the agents' *.yaml vector files")
        ->required();
    merge->add_option("--out", options.outDir,
                      "Folder for the merged files (same names; may equal --in, then the "
                      "originals are kept as *.yaml.bak)")
        ->required();
    merge->add_option("--weights", weights, "lfa (learning from all, default) or equal")
        ->check(CLI::IsMember({"lfa", "equal"}));
    merge->add_flag("--merge-pi", options.mergePi,
                    "Also merge the policy vectors pi (and pibar) with the same weights");
    CLI11_PARSE(app, argc, argv);
    options.weighting = weights == "equal" ? WssWeighting::Equal : WssWeighting::LearningFromAll;
    return runWssMerge(options, std::cout, std::cerr);
}
