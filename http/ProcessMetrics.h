#pragma once
// The process's own figures for GET /metrics, under the names every
// Prometheus client library uses (process_cpu_seconds_total,
// process_resident_memory_bytes, process_open_fds, …), so that the usual
// dashboards and alerts work on phongd unchanged. Read from /proc at each
// scrape; Linux only (elsewhere the text is empty).
//
// Thread: any.
#include <string>

namespace phongd {

// The process_* families in the Prometheus text format, HELP and TYPE lines included.
std::string processMetricsText();

}  // namespace phongd
