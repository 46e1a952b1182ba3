// POSIX implementation of the temp-file / fsync / rename / fsync-folder sequence.
#include "learning/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace fuzzball::learning {

namespace {

std::string errnoText() { return std::strerror(errno); }

std::string folderOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

void fsyncFolder(const std::string& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) throw std::runtime_error(folder + ": cannot open folder to sync: " + errnoText());
    const int rc = ::fsync(fd);
    const std::string err = errnoText();
    ::close(fd);
    if (rc != 0) throw std::runtime_error(folder + ": fsync failed: " + err);
}

}  // namespace

StagedFile::StagedFile(const std::string& target, std::string_view data,
                       const WriteProgress& progress)
    : target_(target) {
    std::vector<char> name(target.begin(), target.end());
    const char suffix[] = ".tmp.XXXXXX";
    name.insert(name.end(), suffix, suffix + sizeof(suffix));  // includes the NUL
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw std::runtime_error(target + ": cannot create temporary file: " + errnoText());
    temp_ = name.data();
    // mkstemp makes the file private (0600); vector files are meant to be shared.
    ::fchmod(fd, 0644);
    constexpr std::size_t kChunk = 64 * 1024;
    std::size_t written = 0;
    try {
        while (written < data.size()) {
            const std::size_t n = std::min(kChunk, data.size() - written);
            const ssize_t rc = ::write(fd, data.data() + written, n);
            if (rc < 0) {
                if (errno == EINTR) continue;
                throw std::runtime_error(temp_ + ": write failed: " + errnoText());
            }
            written += static_cast<std::size_t>(rc);
            if (progress) progress(written);
        }
        if (::fsync(fd) != 0) throw std::runtime_error(temp_ + ": fsync failed: " + errnoText());
    } catch (...) {
        ::close(fd);
        ::unlink(temp_.c_str());
        throw;
    }
    if (::close(fd) != 0) {
        const std::string err = errnoText();
        ::unlink(temp_.c_str());
        throw std::runtime_error(temp_ + ": close failed: " + err);
    }
}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : target_(std::move(other.target_)), temp_(std::move(other.temp_)), done_(other.done_) {
    other.done_ = true;
}

StagedFile::~StagedFile() {
    if (!done_) ::unlink(temp_.c_str());
}

void StagedFile::commit() {
    if (done_) throw std::runtime_error(target_ + ": staged file already committed");
    if (::rename(temp_.c_str(), target_.c_str()) != 0) {
        throw std::runtime_error(target_ + ": rename from " + temp_ + " failed: " + errnoText());
    }
    done_ = true;
    fsyncFolder(folderOf(target_));
}

void atomicWriteFile(const std::string& target, std::string_view data,
                     const WriteProgress& progress) {
    StagedFile(target, data, progress).commit();
}

}  // namespace fuzzball::learning
