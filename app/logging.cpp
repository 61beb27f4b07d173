#include "app/logging.hpp"

#include "actors/log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace labansim::app {

Result<void> configure_logging(const std::string& level, const std::string& file) {
  std::shared_ptr<spdlog::logger> logger;
  try {
    if (file.empty()) {
      logger = std::make_shared<spdlog::logger>("labansim",
                                                std::make_shared<spdlog::sinks::stderr_sink_st>());
    } else {
      logger = std::make_shared<spdlog::logger>(
          "labansim", std::make_shared<spdlog::sinks::basic_file_sink_st>(file, true));
    }
  } catch (const spdlog::spdlog_ex& e) {
    Diagnostics d;
    d.add(Diagnostic{file, {}, "cannot open the log file", "a writable file", e.what(), ""});
    return failure(std::move(d));
  }
  logger->set_pattern("labansim: %l: %v");
  logger->set_level(spdlog::level::from_str(level));
  logger->flush_on(spdlog::level::trace);
  spdlog::set_default_logger(std::move(logger));
  // The libraries' lines go to the same logger.
  const auto threshold = static_cast<actors::log::Level>(static_cast<int>(spdlog::get_level()));
  actors::log::install(threshold, [](actors::log::Level l, std::string_view text) {
    spdlog::default_logger_raw()->log(static_cast<spdlog::level::level_enum>(static_cast<int>(l)),
                                      text);
  });
  return boost::outcome_v2::success();
}

}  // namespace labansim::app
