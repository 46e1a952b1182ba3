// See log.hpp.
#include "agent/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace fuzzball::agent {

std::shared_ptr<spdlog::logger> logger(const std::string& name) {
    if (auto l = spdlog::get(name)) return l;
    auto l = spdlog::stderr_color_mt(name);
    l->set_level(spdlog::get_level());
    return l;
}

void setLogLevel(spdlog::level::level_enum level) {
    spdlog::set_level(level);  // the registry applies it to all existing loggers too
}

}  // namespace fuzzball::agent
