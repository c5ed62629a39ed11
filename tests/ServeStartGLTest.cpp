// How `phongd serve` starts: one server per port (a second exits 69, the
// first goes on alone).
#include "CliProcess.h"
#include "ServerProcess.h"

#include <gtest/gtest.h>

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

std::string readFile(const std::string& path) {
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
    EXPECT_EQ(exitStatusWithin(second, 60000), 69) << readFile(log);
    const std::string text = readFile(log);
    EXPECT_NE(text.find("\"msg\":\"cannot listen\""), std::string::npos) << text;
    EXPECT_EQ(text.find("\"msg\":\"listening\""), std::string::npos) << text;
    std::remove(log.c_str());
    // The first one serves on, alone.
    for (int i = 0; i < 4; ++i) EXPECT_EQ(first.curl({first.url("/v1/health")}).status, 200);
    EXPECT_TRUE(first.alive());
}

}  // namespace
}  // namespace phongd
