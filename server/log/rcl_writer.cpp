// Text log writer; see rcl_writer.hpp.
#include "server/log/rcl_writer.hpp"

#include <cstdio>
#include <filesystem>

#include "server/log/log_files.hpp"

namespace fuzzball::server {

RclWriter::RclWriter(const World& w, std::time_t start) : start_(start) {
    const core::ServerParams& sp = w.sp;
    if (!sp.text_logging) return;
    fixed_ = sp.text_log_fixed;
    dated_ = sp.text_log_dated;
    dir_ = sp.text_log_dir;
    date_format_ = sp.log_date_format;
    compression_ = sp.text_log_compression;
    std::error_code ec;
    if (!dir_.empty()) std::filesystem::create_directories(dir_, ec);
    const std::string name = (fixed_ ? sp.text_log_fixed_name : std::string("incomplete")) + ".rcl";
    path_ = joinDir(dir_, name) + (compression_ > 0 ? ".gz" : "");
    file_.open(path_, compression_);
}

void RclWriter::line(const World& w, std::string_view text) {
    if (!file_.isOpen()) return;
    std::string l = std::to_string(w.time) + "," + std::to_string(w.stoppage) + "\t";
    l += text;
    l += '\n';
    file_.write(l);
}

void RclWriter::close(const World& w) {
    if (!file_.isOpen()) return;
    file_.close();
    if (!fixed_) {
        const std::string final_name = joinDir(dir_, (dated_ ? dateStamp(date_format_, start_) : "") + matchName(w) + ".rcl") +
                                       (compression_ > 0 ? ".gz" : "");
        if (std::rename(path_.c_str(), final_name.c_str()) == 0) path_ = final_name;
    }
}

}  // namespace fuzzball::server
