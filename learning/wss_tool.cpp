// Folder scanning, the weight table and the all-or-nothing write of fuzzball-wss.
#include "learning/wss_tool.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <vector>

#include "learning/atomic_file.hpp"

namespace fuzzball::learning {

namespace fs = std::filesystem;

namespace {

std::string readBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error(p.string() + ": cannot open for reading");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool sameFolder(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::exists(b, ec)) return fs::equivalent(a, b, ec);
    return false;
}

void printTable(const std::vector<WssInput>& inputs, const WssResult& r, std::ostream& out) {
    char line[256];
    std::snprintf(line, sizeof line, "%-12s %-28s %14s %8s\n", "activity", "file", "expertness",
                  "weight");
    out << line;
    for (const auto& a : r.activities) {
        for (std::size_t j = 0; j < inputs.size(); ++j) {
            const std::string name = fs::path(inputs[j].file).filename().string();
            std::snprintf(line, sizeof line, "%-12s %-28s %14.4f %8.4f\n", a.activity.c_str(),
                          name.c_str(), a.expertness[j], a.weights[j]);
            out << line;
        }
    }
}

}  // namespace

int runWssMerge(const WssMergeOptions& o, std::ostream& out, std::ostream& err) {
    const fs::path inDir(o.inDir);
    const fs::path outDir(o.outDir);
    std::error_code ec;
    if (!fs::is_directory(inDir, ec)) {
        err << "fuzzball-wss: --in " << o.inDir << " is not a folder\n";
        return 1;
    }
    if (fs::exists(outDir, ec) && !fs::is_directory(outDir, ec)) {
        err << "fuzzball-wss: --out " << o.outDir << " exists and is not a folder\n";
        return 1;
    }

    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(inDir, ec)) {
        if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
            files.push_back(entry.path());
        }
    }
    if (ec) {
        err << "fuzzball-wss: cannot list " << o.inDir << ": " << ec.message() << "\n";
        return 1;
    }
    std::sort(files.begin(), files.end());  // stable order for the table and the merge
    if (files.empty()) {
        err << "fuzzball-wss: no *.yaml vector files in " << o.inDir << "\n";
        return 1;
    }

    // 1. Validate everything; report every bad file, not just the first.
    std::vector<WssInput> inputs;
    std::vector<std::string> originals;
    bool bad = false;
    for (const auto& f : files) {
        try {
            std::string bytes = readBytes(f);
            inputs.push_back({f.string(), parseVectors(bytes, f.string())});
            originals.push_back(std::move(bytes));
        } catch (const std::exception& e) {
            err << "fuzzball-wss: " << e.what() << "\n";
            bad = true;
        }
    }
    if (bad) {
        err << "fuzzball-wss: nothing written\n";
        return 1;
    }
    WssResult result;
    std::vector<std::string> texts;
    try {
        result = mergeStrategies(inputs, o.weighting, o.mergePi);
        for (const auto& m : result.merged) texts.push_back(formatVectors(m));
    } catch (const std::exception& e) {
        err << "fuzzball-wss: " << e.what() << "\nfuzzball-wss: nothing written\n";
        return 1;
    }

    // 2. Write: stage every file (fsynced temporaries), then rename them all. Backups
    // are renamed first, so an original is never lost.
    const bool inPlace = sameFolder(inDir, outDir);
    try {
        fs::create_directories(outDir);
        std::vector<StagedFile> backups;
        std::vector<StagedFile> staged;
        for (std::size_t j = 0; j < files.size(); ++j) {
            const fs::path target = outDir / files[j].filename();
            if (inPlace) backups.emplace_back(target.string() + ".bak", originals[j]);
            staged.emplace_back(target.string(), texts[j]);
        }
        for (auto& b : backups) b.commit();
        for (auto& s : staged) s.commit();
    } catch (const std::exception& e) {
        err << "fuzzball-wss: writing failed: " << e.what() << "\n";
        return 1;
    }

    for (const auto& n : result.notes) out << "note: " << n << "\n";
    out << "weights ("
        << (o.weighting == WssWeighting::Equal ? "equal" : "learning from all, e = |total_reward|")
        << (o.mergePi ? ", q and pi merged" : ", q merged") << "):\n";
    printTable(inputs, result, out);
    out << "wrote " << files.size() << " file(s) to " << o.outDir
        << (inPlace ? " (originals kept as *.yaml.bak)" : "") << "\n";
    return 0;
}

}  // namespace fuzzball::learning
