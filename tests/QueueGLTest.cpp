// The render queue's bound, seen by a client: once every worker is busy and
// the queue holds as many jobs as --queue allows, a render is refused at once
// with 503, Retry-After and the "busy" problem, rather than queued to wait.
// No assertion is on time: curl's --max-time only keeps a server that queues
// the request anyway from holding the suite for minutes (it then answers
// nothing, status 0, and the test fails on the status).
#include "ServerProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace phongd {
namespace {

using test::HttpAnswer;
using test::ServerProcess;

// Minutes of ray casting on one thread: a job only a cancel ends early.
const std::string kSlowReference = R"({"image": {"width": 1024, "height": 1024},
    "objects": [{"type": "sphere"}], "render": {"shading": "reference", "reference_samples": 16}})";
const std::string kQuickReference = R"({"image": {"width": 16, "height": 16},
    "objects": [{"type": "sphere"}], "render": {"shading": "reference"}})";

std::string postScene(const std::string& scene) {
    return "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " +
           std::to_string(scene.size()) + "\r\n\r\n" + scene;
}

TEST(HttpQueueGLTest, AFullQueueAnswers503WithRetryAfter) {
    // One reference thread, a queue of one, a deadline beyond the test.
    ServerProcess server({"--workers", "1", "--reference-threads", "1", "--queue", "1", "--deadline-ms", "600000"});
    std::vector<int> clients;
    for (int i = 0; i < 2; ++i) {  // the first runs, the second waits in the queue: it is full
        const int fd = server.connectSocket(20000);
        ASSERT_GE(fd, 0);
        const std::string request = postScene(kSlowReference);
        ASSERT_EQ(send(fd, request.data(), request.size(), MSG_NOSIGNAL), static_cast<ssize_t>(request.size()));
        clients.push_back(fd);
        // Until /v1/ready sees the job where it should be: running, then queued.
        const std::string wanted = i == 0 ? "" : "the queue is full";
        for (int tries = 0; tries < 200; ++tries) {
            const HttpAnswer ready = server.curl({"--max-time", "20", server.url("/v1/ready")});
            if (i == 0 ? ready.status == 200 : ready.body.find(wanted) != std::string::npos) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        if (i == 0) {
            ASSERT_TRUE(server.waitForMetric("phongd_workers_busy", 1)) << "the thread takes the first";
        }
    }
    ASSERT_NE(server.curl({"--max-time", "20", server.url("/v1/ready")}).body.find("the queue is full"),
              std::string::npos);

    const HttpAnswer refused = server.curl({"--max-time", "20", "-X", "POST", "-H", "Content-Type: application/json",
                                            "--data-binary", kQuickReference, server.url("/v1/render")});
    EXPECT_EQ(refused.status, 503) << refused.body;
    EXPECT_EQ(refused.header("retry-after"), "1");
    EXPECT_EQ(refused.header("content-type"), "application/problem+json");
    const nlohmann::json problem = nlohmann::json::parse(refused.body, nullptr, false);
    EXPECT_EQ(problem.value("type", ""), "urn:phongd:problem:busy") << refused.body;
    EXPECT_EQ(problem.value("status", 0), 503);

    for (int fd : clients) close(fd);  // both leave, both jobs go: room again
    HttpAnswer after;
    for (int tries = 0; tries < 200 && after.status != 200; ++tries) {
        after = server.curl({"--max-time", "20", "-X", "POST", "-H", "Content-Type: application/json",
                             "--data-binary", kQuickReference, server.url("/v1/render")});
        if (after.status != 200) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_EQ(after.status, 200) << "the queue has room once its jobs are gone";
}

}  // namespace
}  // namespace phongd
