// How `phongd serve` starts: one server per port (a second exits 69, the
// first goes on alone), the log level, and the PHONGD_* variables it does not
// know, warned about in its log.
#include "CliProcess.h"
#include "ServerProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

namespace phongd {
namespace {

using test::HttpAnswer;
using test::ServerProcess;

std::string readLog(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// Waits up to timeoutMs for child to exit: its status, or -1 (then it is
// killed: a second server that listens would otherwise run forever).
int exitStatusWithin(pid_t child, int timeoutMs) {
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (std::chrono::steady_clock::now() < giveUp) {
        int status = 0;
        if (waitpid(child, &status, WNOHANG) == child) return WIFEXITED(status) ? WEXITSTATUS(status) : 1000;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    return -1;
}

TEST(ServeStartGLTest, ASecondServeOnABusyPortExitsSixtyNine) {
    ServerProcess first({"--workers", "1"});
    const std::string log = "/tmp/phongd-second-serve-" + std::to_string(getpid()) + ".log";
    const pid_t second = test::startPhongd({"serve", "--host", "127.0.0.1", "--port", std::to_string(first.port()),
                                            "--workers", "1"},
                                           "", "/dev/null", log);
    // Its workers start (a GL context each) before it binds: seconds on a loaded machine.
    EXPECT_EQ(exitStatusWithin(second, 60000), 69) << readLog(log);
    const std::string text = readLog(log);
    EXPECT_NE(text.find("\"msg\":\"cannot listen\""), std::string::npos) << text;
    EXPECT_EQ(text.find("\"msg\":\"listening\""), std::string::npos) << text;
    std::remove(log.c_str());
    // The first one serves on, alone.
    for (int i = 0; i < 4; ++i) EXPECT_EQ(first.curl({first.url("/v1/health")}).status, 200);
    EXPECT_TRUE(first.alive());
}

TEST(ServeStartGLTest, WarningLevelLogsFailuresOnly) {
    // A deadline no render meets: a 504, which is logged as a warning.
    ServerProcess server({"--workers", "1", "--log-level", "warning", "--deadline-ms", "1", "--cache-bytes", "0"});
    EXPECT_EQ(server.curl({"-H", "X-Request-Id: quiet-1", server.url("/v1/health")}).status, 200);
    EXPECT_EQ(server.curl({"-H", "X-Request-Id: quiet-2", server.url("/no/such/path")}).status, 404);
    EXPECT_EQ(server.curl({"-X", "POST", "-H", "Content-Type: application/json", "-H", "X-Request-Id: loud-1",
                           "--data-binary", test::textbookSphereScene(), server.url("/v1/render")})
                  .status,
              504);
    const std::string failed = server.logLineWith("\"id\":\"loud-1\"");
    ASSERT_FALSE(failed.empty()) << server.log();
    EXPECT_NE(failed.find("\"level\":\"warning\""), std::string::npos) << failed;
    // The lines before it in the log: none of the answers that went well.
    EXPECT_EQ(server.log().find("quiet-1"), std::string::npos) << server.log();
    EXPECT_EQ(server.log().find("quiet-2"), std::string::npos) << "a 404 is logged at info: " << server.log();
    // The start is always said (the port is in it).
    EXPECT_NE(server.log().find("\"msg\":\"listening\""), std::string::npos) << server.log();
}

TEST(ServeStartGLTest, AnUnknownPhongdVariableIsLoggedAsAWarning) {
    setenv("PHONGD_WORKRS", "2", 1);  // a typo of PHONGD_WORKERS
    ServerProcess server({"--workers", "1"});
    unsetenv("PHONGD_WORKRS");
    const std::string line = server.logLineWith("\"variable\":\"PHONGD_WORKRS\"");
    ASSERT_FALSE(line.empty()) << server.log();
    const nlohmann::json entry = nlohmann::json::parse(line);
    EXPECT_EQ(entry.value("level", ""), "warning");
    EXPECT_EQ(entry.value("msg", ""), "not a phongd variable; it is ignored");
}

}  // namespace
}  // namespace phongd
