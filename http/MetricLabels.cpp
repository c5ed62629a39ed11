#include "MetricLabels.h"

#include <array>

namespace phongd {

std::string methodLabel(std::string_view method) {
    static constexpr std::array<std::string_view, 10> kKnown = {"GET",    "HEAD",    "POST",  "PUT",   "DELETE",
                                                               "CONNECT", "OPTIONS", "TRACE", "PATCH", ""};
    for (std::string_view known : kKnown) {
        if (method == known) return std::string(known);
    }
    return "other";
}

std::string statusLabel(int status) { return status >= 100 && status <= 599 ? std::to_string(status) : "other"; }

std::string utf8Label(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const auto lead = static_cast<unsigned char>(text[i]);
        // The sequence's length from its lead byte, and the range its second
        // byte must lie in (which refuses overlong forms and surrogates).
        std::size_t length = 0;
        unsigned char low = 0x80, high = 0xBF;
        if (lead < 0x80) length = 1;
        else if (lead >= 0xC2 && lead <= 0xDF) length = 2;
        else if (lead == 0xE0) length = 3, low = 0xA0;
        else if (lead == 0xED) length = 3, high = 0x9F;
        else if (lead >= 0xE1 && lead <= 0xEF) length = 3;
        else if (lead == 0xF0) length = 4, low = 0x90;
        else if (lead >= 0xF1 && lead <= 0xF3) length = 4;
        else if (lead == 0xF4) length = 4, high = 0x8F;
        bool valid = length > 0 && i + length <= text.size();
        for (std::size_t k = 1; valid && k < length; ++k) {
            const auto byte = static_cast<unsigned char>(text[i + k]);
            valid = k == 1 ? byte >= low && byte <= high : byte >= 0x80 && byte <= 0xBF;
        }
        if (!valid) {
            out += '?';
            ++i;
            continue;
        }
        out.append(text.substr(i, length));
        i += length;
    }
    return out;
}

}  // namespace phongd
