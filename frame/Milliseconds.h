#pragma once
// Stage durations as every timing figure reports them: milliseconds, as a double.
#include <chrono>

namespace phongd {

inline double millisecondsBetween(std::chrono::steady_clock::time_point start,
                                  std::chrono::steady_clock::time_point end) {
    return std::chrono::duration<double, std::milli>(end - start).count();
}

inline double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return millisecondsBetween(start, std::chrono::steady_clock::now());
}

}  // namespace phongd
