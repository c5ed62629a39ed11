#include "JsonNumber.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

namespace phongd::jsonNumber {

// Exact, two passes: the way every number was read before the one-operation path.
JsonNumber readByFromChars(const char* first, const char* last, bool integer, bool negative, JsonNumber number) {
    if (integer && negative) {  // nlohmann: number_integer; "-0" is 0, an index
        std::int64_t v = 0;
        const auto [end, error] = std::from_chars(first, last, v);
        if (error != std::errc() || end != last) return {};
        number.isIndex = v >= 0;
        number.value = double(v);
    } else if (integer) {  // number_unsigned
        std::uint64_t v = 0;
        const auto [end, error] = std::from_chars(first, last, v);
        if (error != std::errc() || end != last) return {};  // past 64 bits: nlohmann reads it as a float
        number.isIndex = v <= UINT32_MAX;
        number.value = double(v);
    } else {  // number_float: correctly rounded, as strtod
        const auto [end, error] = std::from_chars(first, last, number.value);
        if (error != std::errc() || end != last || !std::isfinite(number.value)) return {};
        number.isIndex = false;
    }
    return number;
}

}  // namespace phongd::jsonNumber
