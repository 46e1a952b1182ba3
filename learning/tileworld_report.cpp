// CSV, table and plot writers for the Tileworld experiment.
#include "learning/tileworld_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <set>
#include <sstream>

#include "learning/activity_vectors.hpp"
#include "learning/atomic_file.hpp"

namespace fuzzball::learning {

namespace {

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string displayName(const std::string& a) {
    if (a == "q") return "Q-learning";
    if (a == "phc") return "PHC";
    if (a == "wolf") return "WoLF-PHC";
    if (a == "pdwolf") return "PD-WoLF";
    if (a == "nearest") return "nearest reward (no learning)";
    if (a == "random") return "random reward (no learning)";
    return a;
}

bool findOnPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
        if (::access(candidate.c_str(), X_OK) == 0) return true;
    }
    return false;
}

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

struct Panel {
    std::string title;
    int labels;
    std::vector<std::string> algorithms;
};

std::vector<Panel> panels(const std::vector<RunResult>& runs) {
    std::vector<int> labelCounts;
    for (const auto& r : runs) {
        if (std::find(labelCounts.begin(), labelCounts.end(), r.labels) == labelCounts.end()) {
            labelCounts.push_back(r.labels);
        }
    }
    std::vector<Panel> out;
    for (int l : labelCounts) {
        std::set<std::string> present;  // learners only; baselines would flatten the scale
        for (const auto& r : runs) {
            if (r.labels == l && isKnownAlgorithm(r.algorithm)) present.insert(r.algorithm);
        }
        const std::string suffix = " (" + std::to_string(l) + " labels, K = " +
                                   std::to_string(fuzzyStateCount(l, Tileworld::kVariables)) + ")";
        bool any = false;
        if (present.count("q") && present.count("phc")) {
            out.push_back({"PHC vs Q-learning with FSA" + suffix, l, {"phc", "q"}});
            any = true;
        }
        std::vector<std::string> family;
        for (const char* a : {"phc", "wolf", "pdwolf"}) {
            if (present.count(a)) family.push_back(a);
        }
        if (family.size() >= 2) {
            out.push_back({"PHC vs WoLF vs PD-WoLF" + suffix, l, family});
            any = true;
        }
        if (!any) {
            Panel p{"Tileworld" + suffix, l, {}};
            for (const auto& r : runs) {
                if (r.labels == l) p.algorithms.push_back(r.algorithm);
            }
            out.push_back(p);
        }
    }
    return out;
}

}  // namespace

std::string curvesCsv(const std::vector<RunResult>& runs) {
    std::string s = "algorithm,labels,bin,mean_reward,ci95\n";
    for (const auto& r : runs) {
        for (const auto& p : r.curve) {
            s += r.algorithm + "," + std::to_string(r.labels) + "," + std::to_string(p.bin) + "," +
                 format("%.6f", p.meanReward) + "," + format("%.6f", p.ci95) + "\n";
        }
    }
    return s;
}

std::string summaryCsv(const std::vector<RunResult>& runs) {
    std::string s = "algorithm,labels,mean_last_50_steps,ci95,seconds\n";
    for (const auto& r : runs) {
        s += r.algorithm + "," + std::to_string(r.labels) + "," + format("%.6f", r.meanLast50) + "," +
             format("%.6f", r.ci95Last50) + "," + format("%.3f", r.seconds) + "\n";
    }
    return s;
}

void printSummaryTable(const std::vector<RunResult>& runs, std::ostream& out) {
    char line[160];
    std::snprintf(line, sizeof line, "%-10s %6s %26s %10s %9s\n", "algorithm", "labels",
                  "points/10 steps, last 50", "+-ci95", "seconds");
    out << line;
    for (const auto& r : runs) {
        std::snprintf(line, sizeof line, "%-10s %6d %26.3f %10.3f %9.2f\n", r.algorithm.c_str(),
                      r.labels, r.meanLast50, r.ci95Last50, r.seconds);
        out << line;
    }
}

std::string gnuplotScript(const std::vector<RunResult>& runs, const std::string& csv,
                          const std::string& png, const std::string& terminal) {
    const auto ps = panels(runs);
    const int cols = ps.size() > 1 ? 2 : 1;
    const int rows = static_cast<int>((ps.size() + static_cast<std::size_t>(cols) - 1) /
                                      static_cast<std::size_t>(cols));
    std::ostringstream g;
    g << "# Tileworld learning curves; written by fuzzball-tileworld, rerun with gnuplot.\n"
      << "set terminal " << terminal << " size " << 500 * cols << "," << 340 * rows
      << " font 'sans,9'\n"
      << "set output '" << png << "'\n"
      << "set datafile separator ','\n"
      << "set key top left\nset grid\n"
      << "set xlabel 'time step'\nset ylabel 'reinforcement points per 10 steps'\n"
      << "set xrange [0:*]\n";
    if (ps.size() > 1) g << "set multiplot layout " << rows << "," << cols << "\n";
    const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
    for (const auto& p : ps) {
        g << "set title '" << p.title << "; band: 95% CI'\n";
        g << "plot ";
        for (std::size_t i = 0; i < p.algorithms.size(); ++i) {
            const std::string& a = p.algorithms[i];
            const std::string sel = "(strcol(1) eq '" + a + "' && $2 == " + std::to_string(p.labels);
            const char* colour = colours[i % 4];
            if (i > 0) g << ", \\\n     ";
            g << "'" << csv << "' skip 1 using " << sel << " ? $3*10 : 1/0):($4-$5):($4+$5) "
              << "with filledcurves fc rgb '" << colour << "' fs transparent solid 0.2 noborder notitle, \\\n"
              << "     '" << csv << "' skip 1 using " << sel << " ? $3*10 : 1/0):4 with linespoints "
              << "lc rgb '" << colour << "' pt 7 ps 0.5 lw 2 title '" << displayName(a) << "'";
        }
        g << "\n";
    }
    if (ps.size() > 1) g << "unset multiplot\n";
    return g.str();
}

std::string plotCurves(const std::vector<RunResult>& runs, const std::string& dir) {
    if (!findOnPath("gnuplot")) return "gnuplot not found on PATH";
    namespace fs = std::filesystem;
    const std::string csv = (fs::path(dir) / "curves.csv").string();
    const std::string png = (fs::path(dir) / "curves.png").string();
    const std::string script = (fs::path(dir) / "curves.gp").string();
    for (const char* terminal : {"pngcairo", "png"}) {
        atomicWriteFile(script, gnuplotScript(runs, csv, png, terminal));
        const std::string cmd = "gnuplot " + shellQuote(script) + " 2>/dev/null";
        if (std::system(cmd.c_str()) == 0) return "";
    }
    return "gnuplot failed (see " + script + ")";
}

}  // namespace fuzzball::learning
