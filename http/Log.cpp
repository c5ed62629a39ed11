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

// Set once, before any thread logs.
LogLevel g_minimum = LogLevel::Info;

const char* nameOf(LogLevel level) {
    switch (level) {
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
    case LogLevel::Notice: return "notice";
    }
    return "info";
}

}  // namespace

void initLogging(LogLevel minimum) {
    auto logger = spdlog::stderr_logger_mt("phongd");
    logger->set_pattern("%v");  // the line is the JSON object, nothing around it
    logger->flush_on(spdlog::level::info);
    g_minimum = minimum;
    spdlog::set_default_logger(logger);
}

LogLevel logLevelNamed(const std::string& name) {
    if (name == "warning") return LogLevel::Warning;
    if (name == "error") return LogLevel::Error;
    return LogLevel::Info;
}

void logEvent(LogLevel level, nlohmann::json fields) {
    if (level != LogLevel::Notice && int(level) < int(g_minimum)) return;
    nlohmann::json line = {{"time", utcNow()}, {"level", nameOf(level)}};
    line.update(fields);
    const std::string text = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    switch (level) {
    case LogLevel::Info: spdlog::info("{}", text); break;
    case LogLevel::Warning: spdlog::warn("{}", text); break;
    case LogLevel::Error: spdlog::error("{}", text); break;
    case LogLevel::Notice: spdlog::info("{}", text); break;
    }
}

}  // namespace phongd
