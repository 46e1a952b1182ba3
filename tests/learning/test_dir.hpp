// A fresh temporary folder per test, removed afterwards, and small file-text helpers.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fuzzball::learning::test {

class TempDir {
public:
    explicit TempDir(const std::string& tag) {
        std::string tmpl = (std::filesystem::temp_directory_path() / ("fuzzball-" + tag + "-XXXXXX")).string();
        if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
        path_ = tmpl;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

inline std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeFile(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// The text a version-1 writer would have left for a version-2 vector file's text:
// old format tag, no PD-WoLF slopes (actions, slope, slope2), no activity_count.
inline std::string asVersion1(const std::string& v2) {
    std::istringstream in(v2);
    std::string out;
    bool dropping = false;  // inside a dropped list that continues on further lines
    for (std::string line; std::getline(in, line);) {
        if (dropping && line.rfind("      ", 0) == 0) continue;
        dropping = false;
        for (const char* key : {"    actions:", "    slope:", "    slope2:", "activity_count:"}) {
            dropping |= line.rfind(key, 0) == 0;
        }
        if (dropping) continue;
        if (line == "format: fuzzball-vectors/2") line = "format: fuzzball-vectors/1";
        out += line + "\n";
    }
    return out;
}

}  // namespace fuzzball::learning::test
