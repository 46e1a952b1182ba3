// fuzzball-rcg-stats: prints one game log's strength figures for a team (key=value lines,
// or a CSV row with --csv; --csv-header prints the header only).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "tools/rcg_stats/rcg_stats.hpp"

int main(int argc, char** argv) {
    using namespace fuzzball;
    tools::StatsOptions opt;
    std::string path;
    bool csv = false, header = false;
    CLI::App app{"Strength figures of one game log (text ULG5/ULG6, not gzip)."};
    app.add_option("log", path, "the game log (.rcg)");
    app.add_option("--team", opt.team, "the team to report for")->capture_default_str();
    app.add_option("--clump-distance", opt.clump_distance_m, "clump: players closer than (m)")
        ->capture_default_str();
    app.add_option("--clump-cycles", opt.clump_cycles, "clump: for longer than (cycles)")
        ->capture_default_str();
    app.add_flag("--csv", csv, "print one CSV row");
    app.add_flag("--csv-header", header, "print the CSV header and exit");
    CLI11_PARSE(app, argc, argv);
    if (header) {
        std::cout << tools::csvHeader() << '\n';
        return 0;
    }
    if (path.empty()) {
        std::cerr << "fuzzball-rcg-stats: a game log is needed\n";
        return 2;
    }
    auto log = core::rcg::readGameLogFile(path);
    if (!log) {
        std::cerr << "fuzzball-rcg-stats: " << path << ": " << log.error().describe() << '\n';
        return 1;
    }
    auto st = tools::computeStats(*log, opt);
    if (!st) {
        std::cerr << "fuzzball-rcg-stats: " << st.error().message << '\n';
        return 1;
    }
    if (csv) {
        std::cout << tools::csvRow(*st) << '\n';
        return 0;
    }
    const std::string h = tools::csvHeader(), r = tools::csvRow(*st);
    size_t a = 0, b = 0;
    while (a != std::string::npos) {
        const size_t an = h.find(',', a), bn = r.find(',', b);
        std::cout << h.substr(a, an == std::string::npos ? an : an - a) << '='
                  << r.substr(b, bn == std::string::npos ? bn : bn - b) << '\n';
        a = an == std::string::npos ? an : an + 1;
        b = bn == std::string::npos ? bn : bn + 1;
    }
    return 0;
}
