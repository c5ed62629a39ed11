#include "Log.h"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <ctime>

namespace phongd {

namespace {

std::string utcNow() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const auto millis = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
    char withMillis[40];
    std::snprintf(withMillis, sizeof withMillis, "%s.%03dZ", text, static_cast<int>(millis));
    return withMillis;
}

}  // namespace

void initLogging() {
    auto logger = spdlog::stderr_logger_mt("phongd");
    logger->set_pattern("%v");  // the line is the JSON object, nothing around it
    logger->flush_on(spdlog::level::info);
    spdlog::set_default_logger(logger);
}

void logEvent(LogLevel level, nlohmann::json fields) {
    nlohmann::json line = {{"time", utcNow()},
                           {"level", level == LogLevel::Info ? "info" : level == LogLevel::Warning ? "warning" : "error"}};
    line.update(fields);
    const std::string text = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    switch (level) {
    case LogLevel::Info: spdlog::info("{}", text); break;
    case LogLevel::Warning: spdlog::warn("{}", text); break;
    case LogLevel::Error: spdlog::error("{}", text); break;
    }
}

}  // namespace phongd
