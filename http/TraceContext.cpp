#include "TraceContext.h"

#include <cstdio>
#include <random>

namespace phongd {

namespace {

bool isLowerHex(const std::string& text) {
    for (char c : text) {
        if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
    }
    return true;
}

bool allZero(const std::string& text) { return text.find_first_not_of('0') == std::string::npos; }

}  // namespace

std::optional<TraceParent> parseTraceParent(const std::string& value) {
    // version "-" trace-id "-" parent-id "-" trace-flags: 2+1+32+1+16+1+2.
    // A later version may append fields after a '-': the first four are read.
    constexpr std::size_t kLength = 55;
    if (value.size() < kLength || value[2] != '-' || value[35] != '-' || value[52] != '-') return std::nullopt;
    const std::string version = value.substr(0, 2);
    if (!isLowerHex(version) || version == "ff") return std::nullopt;
    if (version == "00" && value.size() != kLength) return std::nullopt;
    if (version != "00" && value.size() > kLength && value[kLength] != '-') return std::nullopt;
    TraceParent parent{value.substr(3, 32), value.substr(36, 16), value.substr(53, 2)};
    if (!isLowerHex(parent.traceId) || allZero(parent.traceId)) return std::nullopt;
    if (!isLowerHex(parent.parentId) || allZero(parent.parentId)) return std::nullopt;
    if (!isLowerHex(parent.flags)) return std::nullopt;
    return parent;
}

std::string newSpanId() {
    thread_local std::mt19937_64 random{std::random_device{}()};
    unsigned long long id = 0;
    while (id == 0) id = random();
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", id);
    return text;
}

std::string traceParentHeader(const TraceParent& caller, const std::string& spanId) {
    // The version we speak is 00, whatever version the caller spoke.
    return "00-" + caller.traceId + "-" + spanId + "-" + caller.flags;
}

}  // namespace phongd
