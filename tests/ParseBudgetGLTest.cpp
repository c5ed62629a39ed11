// The parse runs under the request's deadline: a mesh file too large to read
// in time is stopped where the deadline finds it, answered 504, and leaves the
// server free for the next request, through the real `phongd serve`.
#include "ServerProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <string>

namespace phongd {
namespace {

using nlohmann::json;
using test::HttpAnswer;
using test::ServerProcess;

TEST(ParseBudgetGLTest, AMeshFileStillBeingReadAtTheDeadlineIsStoppedThere) {
    constexpr int kDeadlineMs = 300;
    ServerProcess server({"--workers", "1", "--deadline-ms", std::to_string(kDeadlineMs)});
    // The largest OBJ the limits admit, 3,990,000 faces in 36 MB: tinyobjloader
    // alone reads it in seconds; nothing reads it within 300 ms.
    std::string obj = "v 0 0 0\\nv 1 0 0\\nv 0 1 0\\n";
    obj.reserve(obj.size() + 3'990'000 * 9);
    for (int i = 0; i < 3'990'000; ++i) obj += "f 1 2 3\\n";
    const std::string scene = R"({"image": {"width": 16, "height": 16}, "objects": [{"type": "mesh", "obj": ")" + obj + "\"}]}";

    const auto start = std::chrono::steady_clock::now();
    const HttpAnswer late = server.render(scene);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(late.status, 504) << late.body;
    // Stopped by the parse's budget (not answered once a whole parse had ended).
    EXPECT_NE(json::parse(late.body).value("detail", "").find("the scene was not read"), std::string::npos) << late.body;
    // A loaded machine uploads 36 MB slowly: the slack is generous, and an
    // unbudgeted parse of this file still takes longer than it.
    EXPECT_LT(seconds, kDeadlineMs / 1000.0 + 8.0);

    EXPECT_EQ(server.curl({server.url("/v1/health")}).status, 200);
    const HttpAnswer next = server.render(R"({"image": {"width": 16, "height": 16}, "objects": [{"type": "sphere"}]})");
    // A 16² sphere is drawn well within 300 ms even on a loaded machine; if not,
    // it is a 504 of its own, never a 503 of a busy worker.
    EXPECT_NE(next.status, 503) << next.body;
}

}  // namespace
}  // namespace phongd
