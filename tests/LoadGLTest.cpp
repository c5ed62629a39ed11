// The real `phongd serve` against slow, idle, departing and pipelining
// clients, and its signals: each test holds sockets open on purpose. No
// assertion is on time: the timeouts here only keep a broken server from
// hanging the suite (curl's 20 s, the sockets' read timeouts).
#include "AdmissionPrediction.h"
#include "ServerProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace phongd {
namespace {

using nlohmann::json;
using test::HttpAnswer;
using test::ServerProcess;

// Tens of seconds to minutes of ray casting on one thread: a job only a cancel ends early.
const std::string kExpensiveReference = R"({"image": {"width": 1024, "height": 1024},
    "objects": [{"type": "sphere"}], "render": {"shading": "reference", "reference_samples": 16}})";
// About a second of ray casting on one thread.
const std::string kSecondOfReference = R"({"image": {"width": 256, "height": 256},
    "objects": [{"type": "sphere"}], "render": {"shading": "reference", "reference_samples": 16}})";
// Predicted over 4 times a 200 ms deadline on one thread, and under the 1 s
// below which nothing is refused (at 128², predicted 2.3 times it, it took a
// third of a second on a quiet machine: a machine twice as fast would meet it).
const std::string kDeadlineMissingReference = R"({"image": {"width": 176, "height": 176},
    "objects": [{"type": "sphere"}], "render": {"shading": "reference", "reference_samples": 16}})";
const std::string kSmallReference = R"({"image": {"width": 16, "height": 16},
    "objects": [{"type": "sphere"}], "render": {"shading": "reference", "reference_samples": 1}})";

std::string post(const std::string& scene, const std::string& extraHeaders = "") {
    return "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " +
           std::to_string(scene.size()) + "\r\n" + extraHeaders + "\r\n" + scene;
}

bool sendAll(int fd, const std::string& bytes) {
    return send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(bytes.size());
}

std::string readAll(int fd) { return ServerProcess::readUntilClosed(fd); }

int statusOf(const std::string& wire) {
    return wire.rfind("HTTP/1.1 ", 0) == 0 ? std::atoi(wire.c_str() + 9) : 0;
}

// The server's first log line containing text, or null (waits for it, bounded).
json logLineWith(const ServerProcess& server, const std::string& text) {
    const std::string line = server.logLineWith(text);
    return line.empty() ? json(nullptr) : json::parse(line, nullptr, false);
}

json logLineFor(const ServerProcess& server, const std::string& id) {
    return logLineWith(server, "\"id\":\"" + id + "\"");
}

HttpAnswer health(const ServerProcess& server) {
    return server.curl({"--max-time", "20", server.url("/v1/health")});
}

// Sockets that each sent the start of a request and then a byte at a time
// from a background thread, for as long as the holder lives.
class Slowloris {
public:
    Slowloris(const ServerProcess& server, int count) {
        for (int i = 0; i < count; ++i) {
            const int fd = server.connectSocket(20000);
            if (fd >= 0 && sendAll(fd, "GET /v1/health HTTP/1.1\r\nHost: x\r\n")) m_fds.push_back(fd);
        }
        m_trickle = std::thread([this] {
            while (!m_stop) {
                for (int fd : m_fds) send(fd, "X", 1, MSG_NOSIGNAL | MSG_DONTWAIT);
                std::this_thread::sleep_for(std::chrono::milliseconds(300));
            }
        });
    }
    ~Slowloris() {
        m_stop = true;
        m_trickle.join();
        for (int fd : m_fds) close(fd);
    }
    const std::vector<int>& fds() const { return m_fds; }

private:
    std::vector<int> m_fds;
    std::atomic<bool> m_stop{false};
    std::thread m_trickle;
};

// --- Slow and idle clients ---

TEST(LoadSlowClientsGLTest, FortySlowlorisConnectionsLeaveHealthAndRendersAnswered) {
    ServerProcess server({"--workers", "1", "--request-timeout-ms", "3000"});
    Slowloris slow(server, 40);
    ASSERT_EQ(slow.fds().size(), 40u);
    EXPECT_EQ(health(server).status, 200);
    EXPECT_EQ(server.render(kSmallReference).status, 200);
    // However steadily its bytes come, a request that is never complete ends
    // at its deadline, with 408.
    EXPECT_EQ(statusOf(readAll(slow.fds().front())), 408);
}

TEST(LoadSlowClientsGLTest, AStalledBodyEndsAt408) {
    ServerProcess server({"--workers", "1", "--request-timeout-ms", "1000"});
    const int fd = server.connectSocket(20000);
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(sendAll(fd, "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                            "Content-Length: 100000\r\n\r\n{\"objects\": ["));
    EXPECT_EQ(statusOf(readAll(fd)), 408);
    close(fd);
    EXPECT_EQ(health(server).status, 200);
}

TEST(LoadSlowClientsGLTest, BodiesInFlightHaveABudget) {
    ServerProcess server({"--workers", "1", "--max-body-bytes", "1000000", "--max-body-bytes-in-flight", "1500000"});
    const std::string head = "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                             "Content-Length: 1000000\r\n\r\n";
    const int stalled = server.connectSocket(20000);  // holds 1 MB of the budget
    ASSERT_GE(stalled, 0);
    ASSERT_TRUE(sendAll(stalled, head + "{\"objects\": ["));
    ASSERT_TRUE(server.waitForMetric("phongd_request_body_bytes_in_flight", 1000000)) << "its head is read";
    const HttpAnswer second = server.raw(head + std::string(1000000, ' '), 20000);
    EXPECT_EQ(second.status, 503) << "two 1 MB bodies would pass the 1.5 MB budget";
    EXPECT_EQ(second.header("retry-after"), "1");
    EXPECT_EQ(server.render(R"({"image": {"width": 8, "height": 8}, "objects": []})").status, 200)
        << "a small body still fits";
    close(stalled);
}

TEST(LoadSlowClientsGLTest, PastTheConnectionLimitIs503AtOnce) {
    ServerProcess server({"--workers", "1", "--max-connections", "8"});
    Slowloris busy(server, 8);  // each is in the middle of a request: none idle
    ASSERT_EQ(busy.fds().size(), 8u);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let each reach its own thread
    const HttpAnswer refused = server.raw("GET /v1/health HTTP/1.1\r\nHost: x\r\n\r\n", 20000);
    EXPECT_EQ(refused.status, 503);
    EXPECT_EQ(refused.header("retry-after"), "1");
    const json line = logLineWith(server, "no room for another connection");
    ASSERT_TRUE(line.is_object()) << server.log();
    EXPECT_EQ(line.value("status", 0), 503);
}

TEST(LoadSlowClientsGLTest, IdleConnectionsMakeRoomForNewOnes) {
    ServerProcess server({"--workers", "1", "--max-connections", "8", "--keep-alive-timeout", "600",
                          "--request-timeout-ms", "600000"});
    std::vector<int> idle;
    for (int i = 0; i < 8; ++i) idle.push_back(server.connectSocket(20000));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    // The ninth is served: the oldest idle connection was closed for it.
    EXPECT_EQ(health(server).status, 200);
    int closedByServer = 0;
    for (int fd : idle) {
        char byte;
        if (recv(fd, &byte, 1, MSG_DONTWAIT) == 0) ++closedByServer;
        close(fd);
    }
    EXPECT_GE(closedByServer, 1);
}

// --- Clients that leave, jobs that are cancelled ---

TEST(LoadCancelGLTest, AClientThatLeavesFreesTheReferenceThread) {
    // One reference thread and a deadline far beyond the test: only a cancel frees it.
    ServerProcess server({"--workers", "1", "--reference-threads", "1", "--deadline-ms", "600000"});
    const int fd = server.connectSocket(20000);
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(sendAll(fd, post(kExpensiveReference, "X-Request-Id: gone-1\r\n")));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    close(fd);
    const HttpAnswer next = server.curl({"--max-time", "20", "-X", "POST", "-H", "Content-Type: application/json",
                                         "--data-binary", kSmallReference, server.url("/v1/render")});
    EXPECT_EQ(next.status, 200) << next.body;
    // The abandoned request's log line: written when it ended, nothing delivered.
    const json line = logLineFor(server, "gone-1");
    ASSERT_TRUE(line.is_object()) << server.log();
    EXPECT_EQ(line.value("status", 0), 499);
}

TEST(LoadCancelGLTest, ReadyIs503WhileTheQueueIsFullAnd200WhenItsJobsLeave) {
    ServerProcess server({"--workers", "1", "--reference-threads", "1", "--queue", "1", "--deadline-ms", "600000"});
    std::vector<int> fds;
    for (int i = 0; i < 3; ++i) {  // one running, one queued: the queue is full (a third may be refused)
        fds.push_back(server.connectSocket(20000));
        ASSERT_TRUE(sendAll(fds.back(), post(kExpensiveReference)));
        if (i == 0) {
            ASSERT_TRUE(server.waitForMetric("phongd_workers_busy", 1)) << "the thread takes the first";
        }
    }
    int ready = 0;
    for (int i = 0; i < 100 && ready != 503; ++i) {
        ready = server.curl({"--max-time", "20", server.url("/v1/ready")}).status;
        if (ready != 503) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_EQ(ready, 503);
    EXPECT_EQ(server.render(kSmallReference).status, 503) << "a full queue refuses";
    for (int fd : fds) close(fd);  // both clients leave: both jobs go
    for (int i = 0; i < 100 && ready != 200; ++i) {
        ready = server.curl({"--max-time", "20", server.url("/v1/ready")}).status;
        if (ready != 200) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_EQ(ready, 200);
    EXPECT_EQ(server.render(kSmallReference).status, 200);
}

TEST(LoadCancelGLTest, ReadyIs503WhileEveryRenderMissesItsDeadline) {
    ServerProcess server({"--workers", "1", "--reference-threads", "1", "--deadline-ms", "200"});
    EXPECT_EQ(server.curl({server.url("/v1/ready")}).status, 200);
    ASSERT_TRUE(test::admittedAndOverrunning(kDeadlineMissingReference, 200.0, 4.0));
    for (int i = 0; i < 3; ++i) EXPECT_EQ(server.render(kDeadlineMissingReference).status, 504);
    const HttpAnswer ready = server.curl({server.url("/v1/ready")});
    EXPECT_EQ(ready.status, 503) << "a balancer should stop sending work here";
    EXPECT_NE(ready.body.find("passed their deadline"), std::string::npos) << ready.body;
    EXPECT_EQ(health(server).status, 200) << "alive: the renders stop at their deadline";
}

// --- The protocol ---

TEST(LoadProtocolGLTest, PipelinedRequestsAreEachAnswered) {
    ServerProcess server({"--workers", "1"});
    const std::string wire = server.exchange("GET /v1/health HTTP/1.1\r\nHost: x\r\nX-Request-Id: pipe-1\r\n\r\n"
                                             "GET /v1/ready HTTP/1.1\r\nHost: x\r\nX-Request-Id: pipe-2\r\n"
                                             "Connection: close\r\n\r\n",
                                             20000, false);
    std::size_t answers = 0;
    for (auto at = wire.find("HTTP/1.1 200"); at != std::string::npos; at = wire.find("HTTP/1.1 200", at + 1)) {
        ++answers;
    }
    EXPECT_EQ(answers, 2u) << wire;
}

TEST(LoadProtocolGLTest, AHundredKilobyteUrlIs414) {
    ServerProcess server({"--workers", "1"});
    const HttpAnswer answer = server.raw("GET /" + std::string(100 * 1024, 'a') + " HTTP/1.1\r\nHost: x\r\n\r\n", 20000);
    EXPECT_EQ(answer.status, 414);
    EXPECT_EQ(health(server).status, 200);
}

TEST(LoadProtocolGLTest, TheLogLineFollowsTheAnswerWithItsWholeTime) {
    ServerProcess server({"--workers", "1"});
    const HttpAnswer answer = server.curl({"-H", "X-Request-Id: log-after-1", server.url("/v1/health")});
    ASSERT_EQ(answer.status, 200);
    const json line = logLineFor(server, "log-after-1");
    ASSERT_TRUE(line.is_object());
    EXPECT_EQ(line.value("status", 0), 200);
    EXPECT_EQ(line.value("sent", false), true);
    EXPECT_GE(line.value("ms", -1.0), 0.0);
}

// --- Signals ---

// Posts scene, sends SIGTERM while it renders, and returns all the server sent back.
std::string answerAcrossSigterm(ServerProcess& server, const std::string& scene) {
    const int fd = server.connectSocket(30000);
    if (fd < 0 || !sendAll(fd, post(scene))) return "";
    if (!server.waitForMetric("phongd_workers_busy", 1)) return "its render never started";
    server.signal(SIGTERM);
    const std::string wire = readAll(fd);
    close(fd);
    return wire;
}

TEST(LoadShutdownGLTest, SigtermDrainsARequestInFlightAndExitsZero) {
    ServerProcess server({"--workers", "1", "--reference-threads", "1", "--drain-ms", "60000"});
    const std::string wire = answerAcrossSigterm(server, kSecondOfReference);
    EXPECT_EQ(statusOf(wire), 200) << wire.substr(0, 300);
    EXPECT_NE(wire.find("Connection: close"), std::string::npos) << wire.substr(0, 300);
    EXPECT_EQ(server.waitForExit(30000), 0);
}

TEST(LoadShutdownGLTest, WhatOutlastsTheDrainIsCancelledAndTheExitIsZero) {
    ServerProcess server({"--workers", "1", "--reference-threads", "1", "--drain-ms", "500",
                          "--deadline-ms", "600000"});
    const std::string wire = answerAcrossSigterm(server, kExpensiveReference);
    EXPECT_EQ(statusOf(wire), 503) << wire.substr(0, 300);
    EXPECT_NE(wire.find("the service is stopping"), std::string::npos) << wire.substr(0, 300);
    EXPECT_EQ(server.waitForExit(30000), 0);
}

TEST(LoadShutdownGLTest, ASecondSigtermExitsAtOnce) {
    ServerProcess server({"--workers", "1", "--reference-threads", "1", "--drain-ms", "600000",
                          "--deadline-ms", "600000"});
    const int fd = server.connectSocket(30000);
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(sendAll(fd, post(kExpensiveReference)));
    ASSERT_TRUE(server.waitForMetric("phongd_workers_busy", 1));
    server.signal(SIGTERM);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // an exit, if any, would come in this time
    EXPECT_EQ(server.waitForExit(0), -1) << "the first one drains";
    server.signal(SIGTERM);
    EXPECT_EQ(server.waitForExit(20000), 128 + SIGTERM);
    close(fd);
}

TEST(LoadShutdownGLTest, SighupKeepsServing) {
    ServerProcess server({"--workers", "1", "--reference-threads", "1"});
    const int fd = server.connectSocket(30000);
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(sendAll(fd, post(kSecondOfReference, "Connection: close\r\n")));
    ASSERT_TRUE(server.waitForMetric("phongd_workers_busy", 1)) << "the request is in flight";
    server.signal(SIGHUP);
    EXPECT_EQ(statusOf(readAll(fd)), 200) << "the request in flight is answered";
    close(fd);
    EXPECT_TRUE(server.alive());
    EXPECT_EQ(health(server).status, 200);
}

}  // namespace
}  // namespace phongd
