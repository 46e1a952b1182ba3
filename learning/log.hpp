// The "learning" logger: the one registered under that name if the application
// made one (levels set from its config), else a stderr logger created on first use.
#pragma once

#include <spdlog/spdlog.h>

#include <memory>

namespace fuzzball::learning {

std::shared_ptr<spdlog::logger> learningLogger();

}  // namespace fuzzball::learning
