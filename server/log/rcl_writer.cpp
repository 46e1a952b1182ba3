// Text log writer; see rcl_writer.hpp.
#include "server/log/rcl_writer.hpp"

#include "server/log/log_files.hpp"

namespace fuzzball::server {

RclWriter::RclWriter(const World& w) {
    if (!w.sp.text_logging) return;
    fixed_ = w.sp.text_log_fixed;
    dated_ = w.sp.text_log_dated;
    dir_ = w.sp.text_log_dir;
    date_format_ = w.sp.log_date_format;
    const std::string name = fixed_ ? (dated_ ? dateStamp(date_format_) : "") + w.sp.text_log_fixed_name + ".rcl"
                                    : std::string("incomplete.rcl");
    path_ = joinDir(dir_, name);
    file_ = std::fopen(path_.c_str(), "w");
}

RclWriter::~RclWriter() {
    if (file_) std::fclose(file_);
}

void RclWriter::line(const World& w, std::string_view text) {
    if (!file_) return;
    std::string l = std::to_string(w.time) + "," + std::to_string(w.stoppage) + "\t";
    l += text;
    l += '\n';
    std::fwrite(l.data(), 1, l.size(), file_);
}

void RclWriter::close(const World& w) {
    if (!file_) return;
    std::fclose(file_);
    file_ = nullptr;
    if (!fixed_) {
        const std::string final_name =
            joinDir(dir_, (dated_ ? dateStamp(date_format_) : "") + matchName(w) + ".rcl");
        std::rename(path_.c_str(), final_name.c_str());
    }
}

}  // namespace fuzzball::server
