// One log output file, plain or gzip-compressed (game_log_compression / text_log_compression
// 1..9 through zlib), written in whole lines so that a stopped server leaves nothing
// half-written once close() ran.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace fuzzball::server {

class LogFile {
public:
    LogFile() = default;
    ~LogFile();
    LogFile(const LogFile&) = delete;
    LogFile& operator=(const LogFile&) = delete;

    // Opens `path` (".gz" is appended by the caller when compressing); false on failure.
    bool open(const std::string& path, int compression);
    void write(std::string_view text);
    void flush();
    void close();
    bool isOpen() const { return plain_ != nullptr || gz_ != nullptr; }
    const std::string& path() const { return path_; }

private:
    std::FILE* plain_ = nullptr;
    void* gz_ = nullptr;  // gzFile
    std::string path_;
};

}  // namespace fuzzball::server
