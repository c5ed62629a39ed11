#pragma once
// How many random cases, levels or points a sampled test checks: its full
// count in an ordinary build, a smaller one in the ASan and UBSan build
// (PHONGD_SANITIZE, set by tests/CMakeLists.txt), where such a test's own
// brute-force checking (rays against every triangle, hundreds of thousands of
// numbers parsed twice) runs 30 to 70 times slower than in Release and held
// the sanitizer stage's two cores for minutes. What the sanitizers look for,
// an invalid access or undefined behaviour in phongd's code, the smaller count
// reaches by the same code paths; how tight and how safe a bound is over many
// cases is the ordinary build's to show, at the full count. A test keeps its
// count where the smaller one misses a planted bug the full one catches
// (ChordCellsTest with a quarter of its points no longer caught
// scripts/mutate.py's chord_cell_light_fixed).

namespace phongd::test {

#ifdef PHONGD_SANITIZE
inline constexpr bool kSanitizerBuild = true;
#else
inline constexpr bool kSanitizerBuild = false;
#endif

constexpr int sampleCount(int full, int underSanitizers) { return kSanitizerBuild ? underSanitizers : full; }

}  // namespace phongd::test
