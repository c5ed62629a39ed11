#pragma once
// Structured logs: one JSON object per line on stderr.
#include <nlohmann/json.hpp>

namespace phongd {

// Notice: the service's start and stop, written whatever the minimum level,
// so that even a quiet log says where the service listens.
enum class LogLevel { Info, Warning, Error, Notice };

// Sets up the stderr logger; call once before logging. Lines below minimum
// are dropped (Notice lines never are).
void initLogging(LogLevel minimum = LogLevel::Info);

// "info", "warning", "error" (serve's --log-level); anything else is Info.
LogLevel logLevelNamed(const std::string& name);

// Writes fields as one line, with "time" (UTC, ISO 8601) and "level" added first.
void logEvent(LogLevel level, nlohmann::json fields);

}  // namespace phongd
