// Lookup or creation of the "learning" logger.
#include "learning/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace fuzzball::learning {

std::shared_ptr<spdlog::logger> learningLogger() {
    if (auto logger = spdlog::get("learning")) return logger;
    try {
        return spdlog::stderr_color_mt("learning");
    } catch (const spdlog::spdlog_ex&) {
        // Another thread registered it between get() and here.
        return spdlog::get("learning");
    }
}

}  // namespace fuzzball::learning
