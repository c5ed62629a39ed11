#pragma once
// `phongd serve`: the HTTP service until SIGINT or SIGTERM.
#include "ServiceConfig.h"

namespace phongd {

// Returns the process exit status: 0 after a clean stop, 1 when the service
// could not start (no render worker, or the address cannot be bound).
int runServeCommand(ServiceConfig config);

}  // namespace phongd
