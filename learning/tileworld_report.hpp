// Output of the Tileworld experiment: curves.csv, summary.csv, the summary table and
// curves.png (drawn by gnuplot, the thesis's figures 4.1 and 4.2).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "learning/tileworld_experiment.hpp"

namespace fuzzball::learning {

// algorithm,labels,bin,mean_reward,ci95
std::string curvesCsv(const std::vector<RunResult>& runs);
// algorithm,labels,mean_last_50_steps,ci95,seconds
std::string summaryCsv(const std::vector<RunResult>& runs);
void printSummaryTable(const std::vector<RunResult>& runs, std::ostream& out);

// gnuplot script that reads curvesCsvPath and writes pngPath: for each label count a
// "PHC vs Q-learning" panel (when both ran) and a "PHC vs WoLF vs PD-WoLF" panel
// (when two of them ran); one panel of every run otherwise.
std::string gnuplotScript(const std::vector<RunResult>& runs, const std::string& curvesCsvPath,
                          const std::string& pngPath, const std::string& terminal);

// Writes DIR/curves.gp and runs gnuplot on it (pngcairo, else png). Returns "" on
// success, else why no PNG was made (gnuplot missing or failing); never throws for
// a missing gnuplot.
std::string plotCurves(const std::vector<RunResult>& runs, const std::string& dir);

}  // namespace fuzzball::learning
