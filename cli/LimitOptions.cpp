#include "LimitOptions.h"

#include "LimitTable.h"

#include <CLI/CLI.hpp>

#include <limits>

namespace phongd {

void addLimitOptions(CLI::App* command, Limits& limits) {
    for (const LimitDescriptor& limit : limitTable()) {
        if (limit.flag.empty()) continue;
        std::visit(
            [&](auto member) {
                CLI::Option* option = command->add_option(limit.flag, limits.*member, limit.help)
                                          ->envname(limit.env)
                                          ->capture_default_str();
                if (!limit.allowed.empty()) {
                    option->check(CLI::IsMember(limit.allowed));
                } else if (limit.maximum == std::numeric_limits<long long>::max()) {
                    // Bounded below only: --help says "≥ 1", not the type's largest value.
                    const long long minimum = limit.minimum;
                    option->check(CLI::Validator(
                        [minimum](std::string& text) {
                            long long value = 0;
                            if (!CLI::detail::lexical_cast(text, value)) return "Value " + text + " is not a whole number";
                            return value < minimum ? "Value " + text + " is below " + std::to_string(minimum) : std::string();
                        },
                        "≥ " + std::to_string(minimum)));
                } else {
                    option->check(CLI::Range(limit.minimum, limit.maximum));
                }
            },
            limit.member);
    }
}

}  // namespace phongd
