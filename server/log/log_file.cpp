// LogFile; see log_file.hpp.
#include "server/log/log_file.hpp"

#include <zlib.h>

#include <algorithm>

namespace fuzzball::server {

LogFile::~LogFile() { close(); }

bool LogFile::open(const std::string& path, int compression) {
    close();
    path_ = path;
    if (compression > 0) {
        const std::string mode = "wb" + std::to_string(std::clamp(compression, 1, 9));
        gz_ = gzopen(path.c_str(), mode.c_str());
    } else {
        plain_ = std::fopen(path.c_str(), "wb");
    }
    return isOpen();
}

void LogFile::write(std::string_view text) {
    if (plain_) std::fwrite(text.data(), 1, text.size(), plain_);
    else if (gz_ && !text.empty()) gzwrite(static_cast<gzFile>(gz_), text.data(), static_cast<unsigned>(text.size()));
}

void LogFile::flush() {
    if (plain_) std::fflush(plain_);
    else if (gz_) gzflush(static_cast<gzFile>(gz_), Z_SYNC_FLUSH);
}

void LogFile::close() {
    if (plain_) std::fclose(plain_);
    if (gz_) gzclose(static_cast<gzFile>(gz_));
    plain_ = nullptr;
    gz_ = nullptr;
}

}  // namespace fuzzball::server
