#pragma once
// Structured logs: one JSON object per line on stderr.
#include <nlohmann/json.hpp>

namespace phongd {

enum class LogLevel { Info, Warning, Error };

// Sets up the stderr logger; call once before logging.
void initLogging();

// Writes fields as one line, with "time" (UTC, ISO 8601) and "level" added first.
void logEvent(LogLevel level, nlohmann::json fields);

}  // namespace phongd
