#pragma once
// A test suite that shares one `phongd serve` among its tests: started before
// the suite's first test with the suite's flags, stopped after its last.
// Starting a server costs a GL context and a warm-up, far more than most
// requests a test sends it. A suite names its flags once:
//
//     class HttpLimitsGLTest : public test::SharedServerTest<HttpLimitsGLTest> {
//     public:
//         static std::vector<std::string> serverFlags() { return {"--workers", "1"}; }
//     };
//
// and its tests reach the server as `server`. A test that
// needs other flags starts its own ServerProcess.
#include "ServerProcess.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace phongd::test {

template <typename Suite>
class SharedServerTest : public testing::Test {
protected:
    static void SetUpTestSuite() { server = std::make_unique<ServerProcess>(Suite::serverFlags()); }
    static void TearDownTestSuite() { server.reset(); }
    inline static std::unique_ptr<ServerProcess> server;
};

}  // namespace phongd::test
