// Crash-safe file replacement: write <name>.tmp.XXXXXX in the target's folder, fsync
// it, rename it over the target, fsync the folder. A reader sees either the old or
// the new file, never a truncated one, even if the writer is killed mid-write.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace fuzzball::learning {

// Called after each chunk written to the temporary file with the bytes written so
// far; lets tests stop a writer half-way (kill, throw).
using WriteProgress = std::function<void(std::size_t bytesWritten)>;

// A temporary file written and fsynced but not yet renamed. Removed on destruction
// unless committed, so a failed batch leaves nothing behind.
class StagedFile {
public:
    StagedFile(const std::string& target, std::string_view data, const WriteProgress& progress = {});
    ~StagedFile();
    StagedFile(StagedFile&& other) noexcept;
    StagedFile& operator=(StagedFile&&) = delete;
    StagedFile(const StagedFile&) = delete;
    StagedFile& operator=(const StagedFile&) = delete;

    // Renames over the target and fsyncs the folder. Throws std::runtime_error.
    void commit();
    const std::string& target() const { return target_; }
    const std::string& tempPath() const { return temp_; }

private:
    std::string target_;
    std::string temp_;
    bool done_ = false;
};

// StagedFile(target, data).commit(). Throws std::runtime_error naming the path.
void atomicWriteFile(const std::string& target, std::string_view data,
                     const WriteProgress& progress = {});

}  // namespace fuzzball::learning
