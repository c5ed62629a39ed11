#pragma once
// The limit flags of every subcommand, one per flagged row of the limit
// table (api/LimitTable.h): its flag, its PHONGD_* variable, its values.
#include "Limits.h"

namespace CLI {
class App;
}

namespace phongd {

void addLimitOptions(CLI::App* command, Limits& limits);

}  // namespace phongd
