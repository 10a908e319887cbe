#pragma once
// spdlog loggers: one per trial, writing to its train.log and, optionally, the console.
#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace sacher::core {

/// A logger named `name` that appends to `file` (created if needed; empty: no file) and to
/// stderr when `console` is true. Level from `level` ("debug", "info", "warn", "error").
std::shared_ptr<spdlog::logger> make_logger(const std::string& name, const std::string& file,
                                            bool console, const std::string& level = "info");

}  // namespace sacher::core
