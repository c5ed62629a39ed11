#pragma once
// What the running binary was built from, for figures and answers that must
// say so (the bench's CSV).

namespace phongd {

// The git commit of the sources (12 hex digits), with "-dirty" where tracked
// files outside docs/ had changes, or "unknown" outside a checkout. Written at
// every build by cmake/BuildCommit.cmake.
const char* buildCommit();
// The project's version (CMakeLists.txt).
const char* buildVersion();

}  // namespace phongd
