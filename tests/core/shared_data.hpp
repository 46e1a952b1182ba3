// Test helper: locates ../shared (FUZZBALL_SHARED_DIR overrides) and reads the recorded
// client logs of ../shared/rcss-traces line by line. Every C++ test that needs the
// recordings finds them through sharedDir() and FUZZBALL_REQUIRE_SHARED, so all of them
// agree on where the folder is and on what happens when it is missing.
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace fuzzball::test {

// FUZZBALL_SHARED_DIR when set and not empty, else the folder `shared` beside the source tree.
inline std::filesystem::path sharedDirLocation() {
    if (const char* env = std::getenv("FUZZBALL_SHARED_DIR"); env && *env) return env;
    return std::filesystem::path(FUZZBALL_SOURCE_DIR "/../shared").lexically_normal();
}

// The shared folder if it holds rcss-traces/, else nullopt.
inline std::optional<std::filesystem::path> sharedDir() {
    const std::filesystem::path dir = sharedDirLocation();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir / "rcss-traces", ec)) return std::nullopt;
    return dir;
}

// CI=true (or 1 / yes): a test that cannot run there must fail, or a missing checkout of
// the recordings would leave every conformance test skipped and the run green.
inline bool runningInCi() {
    const char* env = std::getenv("CI");
    if (!env) return false;
    std::string v(env);
    std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
    return v == "true" || v == "1" || v == "yes";
}

inline std::string missingSharedMessage() {
    return (sharedDirLocation() / "rcss-traces").string() +
           " not found: the rcssserver recordings are not part of the repo; put the folder "
           "holding rcss-traces/ beside the checkout or set FUZZBALL_SHARED_DIR to it" +
           (runningInCi() ? " (CI: a missing folder is a failure, not a skip)" : "");
}

// Skips the test (outside CI) or fails it (in CI) when the recordings are missing. Usable in
// TEST bodies and in SetUp(); FUZZBALL_REQUIRE_SHARED(var) also binds `var` to the folder.
#define FUZZBALL_REQUIRE_RECORDINGS()                                          \
    if (!::fuzzball::test::sharedDir()) {                                      \
        if (::fuzzball::test::runningInCi()) {                                 \
            GTEST_FAIL() << ::fuzzball::test::missingSharedMessage();          \
        }                                                                      \
        GTEST_SKIP() << ::fuzzball::test::missingSharedMessage();              \
    }

#define FUZZBALL_REQUIRE_SHARED(var) \
    FUZZBALL_REQUIRE_RECORDINGS();   \
    const std::filesystem::path var = *::fuzzball::test::sharedDir()

// Scenario directories of rcss-traces, sorted.
inline std::vector<std::filesystem::path> scenarioDirs(const std::filesystem::path& shared) {
    std::vector<std::filesystem::path> out;
    for (const auto& e : std::filesystem::directory_iterator(shared / "rcss-traces")) {
        if (e.is_directory()) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

inline std::vector<std::filesystem::path> filesWithExtension(const std::filesystem::path& dir,
                                                             const std::string& ext) {
    std::vector<std::filesystem::path> out;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

struct LogLine {
    int line_no = 0;
    int cycle = 0;
    bool recv = true;
    std::string message;
};

// `CYCLE<TAB>RECV|SEND<TAB>message`; `\n` and `\\` escapes undone.
inline std::vector<LogLine> readLog(const std::filesystem::path& file, std::string* error) {
    std::vector<LogLine> out;
    std::ifstream in(file);
    std::string line;
    int no = 0;
    while (std::getline(in, line)) {
        ++no;
        if (line.empty()) continue;
        const auto t1 = line.find('\t');
        const auto t2 = t1 == std::string::npos ? t1 : line.find('\t', t1 + 1);
        if (t2 == std::string::npos) {
            if (error) *error = file.string() + ":" + std::to_string(no) + ": no two tabs";
            return {};
        }
        LogLine l;
        l.line_no = no;
        l.cycle = std::atoi(line.substr(0, t1).c_str());
        const std::string dir = line.substr(t1 + 1, t2 - t1 - 1);
        l.recv = dir == "RECV";
        if (!l.recv && dir != "SEND") {
            if (error) *error = file.string() + ":" + std::to_string(no) + ": bad direction";
            return {};
        }
        std::string msg;
        for (size_t i = t2 + 1; i < line.size(); ++i) {
            if (line[i] == '\\' && i + 1 < line.size()) {
                msg += line[i + 1] == 'n' ? '\n' : line[i + 1];
                ++i;
            } else {
                msg += line[i];
            }
        }
        l.message = std::move(msg);
        out.push_back(std::move(l));
    }
    return out;
}

inline std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace fuzzball::test
