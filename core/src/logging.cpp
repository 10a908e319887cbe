#include "sacher/core/logging.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include "sacher/core/check.h"

namespace sacher::core {

std::shared_ptr<spdlog::logger> make_logger(const std::string& name, const std::string& file,
                                            bool console, const std::string& level) {
  std::vector<spdlog::sink_ptr> sinks;
  if (!file.empty()) {
    try {
      sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(file, false));
    } catch (const spdlog::spdlog_ex& e) {
      SACHER_CHECK(false, file << ": cannot open the log file (" << e.what() << ")");
    }
  }
  if (console) sinks.push_back(std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  auto logger = std::make_shared<spdlog::logger>(name, sinks.begin(), sinks.end());
  const auto lvl = spdlog::level::from_str(level);
  SACHER_CHECK(lvl != spdlog::level::off || level == "off", "unknown log level '" << level << "'");
  logger->set_level(lvl);
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  logger->flush_on(spdlog::level::info);
  return logger;
}

}  // namespace sacher::core
