#pragma once
// `phongd serve`: the HTTP service until SIGINT or SIGTERM.
#include "ServiceConfig.h"

#include <string>
#include <vector>

namespace phongd {

// Returns the process exit status (ExitCodes.h): 0 after a clean stop, 70 when
// no render worker could start, 69 when the address cannot be bound (another
// process listens on it). unknownVariables: PHONGD_* names in the environment
// that no option reads, logged as warnings.
int runServeCommand(ServiceConfig config, const std::vector<std::string>& unknownVariables = {});

}  // namespace phongd
