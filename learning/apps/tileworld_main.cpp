// fuzzball-tileworld: the thesis's Tileworld experiment (section 4.1) for any set of
// learners; writes curves.csv, summary.csv and curves.png into --out.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "learning/atomic_file.hpp"
#include "learning/fuzzy_state_space.hpp"
#include "learning/learner_params.hpp"
#include "learning/log.hpp"
#include "learning/tileworld_experiment.hpp"
#include "learning/tileworld_report.hpp"
#include "learning/vector_file.hpp"

namespace {

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) {
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace fuzzball::learning;
    CLI::App app{
        "Fuzzball Tileworld experiment (thesis 3.4, 4.1): fuzzy state aggregation with Q-learning, "
        "PHC, WoLF-PHC and PD-WoLF. Every game starts with fresh vectors; results are mean "
        "reinforcement points per 10-step bin over the games, with 95% confidence half-widths."};
    std::string algorithms = "q,phc,wolf,pdwolf";
    std::string labels = "3";
    std::string outDir;
    std::string configPath;
    bool noPlot = false;
    ExperimentConfig config;
    const unsigned hw = std::thread::hardware_concurrency();
    config.threads = hw == 0 ? 1 : static_cast<int>(hw);
    app.add_option("--algorithms", algorithms,
                   "Comma-separated learners: q, phc, wolf, pdwolf; also the non-learning "
                   "reference policies nearest, random")
        ->capture_default_str();
    app.add_option("--games", config.games, "Games per algorithm")->capture_default_str();
    app.add_option("--steps", config.steps, "Time steps per game (multiple of 10)")
        ->capture_default_str();
    app.add_option("--labels", labels, "Fuzzy labels per state variable (2..9); a comma list runs each")
        ->capture_default_str();
    app.add_option("--seed", config.seed, "Seed of every random number")->capture_default_str();
    app.add_option("--out", outDir, "Folder for curves.csv, summary.csv, curves.png")->required();
    app.add_option("--threads", config.threads,
                   "Worker threads (results do not depend on it); default: all cores")
        ->capture_default_str();
    app.add_option("--config", configPath,
                   "YAML file with a `learner:` map (alpha, gamma, delta, delta_w, delta_l, "
                   "initial_q, selection); default: built-in values of config/learning_defaults.yaml");
    double alpha = 0.0;
    auto* alphaOption = app.add_option(
        "--alpha", alpha, "Override the q learning rate alpha (e.g. 0.03 for 5 labels, see docs/experiments.md)");
    app.add_flag("--no-plot", noPlot, "Do not run gnuplot");
    std::string vectorsDir;
    int saveGames = 3;
    app.add_option("--save-vectors", vectorsDir,
                   "Also save the final vectors of the first --save-games games of each learner as "
                   "vector files DIR/<algorithm>-<labels>/game<g>.yaml (activity 'tileworld'), e.g. "
                   "for fuzzball-wss merge");
    app.add_option("--save-games", saveGames, "Games whose vectors --save-vectors keeps")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    CLI11_PARSE(app, argc, argv);

    auto log = learningLogger();
    try {
        config.algorithms = splitList(algorithms);
        config.labels.clear();
        for (const auto& l : splitList(labels)) {
            std::size_t used = 0;
            const int n = std::stoi(l, &used);
            if (used != l.size()) throw std::invalid_argument("bad --labels value '" + l + "'");
            config.labels.push_back(n);
        }
        if (!configPath.empty()) config.params = loadLearnerParams(configPath);
        if (alphaOption->count() > 0) {
            config.params.alpha = alpha;
            validate(config.params);
        }
        for (int l : config.labels) {
            const double gain = config.params.alpha * maxSquaredMembershipSum(l, Tileworld::kVariables);
            if (gain >= 2.0) {
                log->warn("{} labels: alpha * max sum_k mu_k^2 = {:.2f} >= 2, so the q update (2.6) "
                          "diverges; alpha < {:.4f} keeps it stable (--alpha or --config)",
                          l, gain, 2.0 * config.params.alpha / gain);
            }
        }

        const bool tty = ::isatty(STDERR_FILENO) != 0;
        const auto progress = [&](std::size_t run, std::size_t runs, int done) {
            const std::size_t a = run % config.algorithms.size();
            const std::size_t l = run / config.algorithms.size();
            char line[160];
            std::snprintf(line, sizeof line, "[%zu/%zu] %s, %d labels: %d/%d games", run + 1, runs,
                          config.algorithms[a].c_str(), config.labels[l], done, config.games);
            if (tty) {
                std::cerr << "\r" << line << "   " << (done == config.games ? "\n" : "") << std::flush;
            } else if (done == config.games) {
                std::cerr << line << "\n";
            }
        };
        const auto start = std::chrono::steady_clock::now();
        const auto runs = runExperiment(config, progress);
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        std::filesystem::create_directories(outDir);
        const std::string dir = std::filesystem::path(outDir).string();
        atomicWriteFile(dir + "/curves.csv", curvesCsv(runs));
        atomicWriteFile(dir + "/summary.csv", summaryCsv(runs));
        std::cout << "Tileworld: " << config.games << " games x " << config.steps << " steps, seed "
                  << config.seed << ", " << config.threads << " thread(s), alpha " << config.params.alpha
                  << ", " << total << " s\n";
        printSummaryTable(runs, std::cout);
        std::cout << "wrote " << dir << "/curves.csv, " << dir << "/summary.csv";
        if (!noPlot) {
            const std::string why = plotCurves(runs, dir);
            if (why.empty()) {
                std::cout << ", " << dir << "/curves.png";
            } else {
                log->warn("no curves.png: {}; the CSV files are complete", why);
            }
        }
        std::cout << "\n";
        if (!vectorsDir.empty()) {
            // Replaying a game is deterministic, so the saved vectors are exactly those
            // of games 0.. of the experiment.
            for (int l : config.labels) {
                for (const auto& a : config.algorithms) {
                    if (!isKnownAlgorithm(a)) continue;  // baselines learn nothing
                    const auto folder = std::filesystem::path(vectorsDir) / (a + "-" + std::to_string(l));
                    std::filesystem::create_directories(folder);
                    for (int g = 0; g < std::min(saveGames, config.games); ++g) {
                        AgentVectors agent;
                        agent.team = "Tileworld";
                        agent.unum = g + 1;
                        agent.games = 1;
                        playGame(a, l, config, g, &agent.activities["tileworld"]);
                        saveVectors((folder / ("game" + std::to_string(g) + ".yaml")).string(), agent);
                    }
                    std::cout << "saved vectors of " << std::min(saveGames, config.games) << " game(s) to "
                              << folder.string() << "\n";
                }
            }
        }
    } catch (const std::exception& e) {
        std::cerr << "fuzzball-tileworld: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
