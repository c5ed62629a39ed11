// SIGTERM with --unready-ms: /v1/ready answers 503 at once, while the service
// still accepts and renders for that long, so that a balancer learning of the
// stop from the probe alone stops sending before the listener closes; then
// the usual drain and exit 0. Without it, the listener closes at once.
#include "ServerProcess.h"

#include <gtest/gtest.h>

#include <csignal>
#include <string>

namespace phongd {
namespace {

using test::HttpAnswer;
using test::ServerProcess;

const std::string& kTextbook = test::textbookSphereScene();

TEST(LoadUnreadyGLTest, SigtermTurnsReadyTo503WhileStillServing) {
    // Long enough for the few requests below on a busy machine; nothing here
    // asserts on time.
    ServerProcess server({"--unready-ms", "20000", "--drain-ms", "1000"});
    ASSERT_EQ(server.curl({server.url("/v1/ready")}).status, 200);
    server.signal(SIGTERM);
    HttpAnswer ready;
    for (int i = 0; i < 100 && ready.status != 503; ++i) ready = server.curl({server.url("/v1/ready")});
    EXPECT_EQ(ready.status, 503) << ready.body;
    EXPECT_NE(ready.body.find("the service is stopping"), std::string::npos) << ready.body;
    // Still accepting, still rendering, still alive.
    EXPECT_EQ(server.render(kTextbook).status, 200);
    EXPECT_EQ(server.curl({server.url("/v1/health")}).status, 200);
    EXPECT_TRUE(server.alive());
    // A second signal ends the wait at once, as it ends a drain.
    server.signal(SIGTERM);
    EXPECT_EQ(server.waitForExit(20000), 128 + SIGTERM);
}

TEST(LoadUnreadyGLTest, TheUnreadyTimeEndsInTheDrainAndExitZero) {
    ServerProcess server({"--unready-ms", "300", "--drain-ms", "1000"});
    ASSERT_EQ(server.curl({server.url("/v1/ready")}).status, 200);
    server.signal(SIGTERM);
    EXPECT_EQ(server.waitForExit(30000), 0);
}

}  // namespace
}  // namespace phongd
