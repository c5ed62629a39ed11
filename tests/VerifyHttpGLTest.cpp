// `"render": {"verify": "full"}` through the real `phongd serve`: /v1/compare
// answers the loop's last frame against the reference with a `verify`
// object, /v1/render its image with Phongd-Verified-Error; a bad value is a
// 422 at its field; a verified job is admitted on the reference's cost and
// stops at its deadline like any other.
#include "AdmissionPrediction.h"
#include "ServerProcess.h"
#include "SharedServerTest.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace phongd {
namespace {

using nlohmann::json;
using test::HttpAnswer;
using test::ServerProcess;

// A shiny sphere whose shading and level the scene forces (Gouraud at level
// 6): 90/255 unverified against its 8/255 (VerifiedRenderGLTest has it too,
// and says why it is no longer a scene the model predicts wrongly).
std::string overItsBudgetScene(bool verify) {
    json scene = json::parse(R"({"image": {"width": 64, "height": 48}, "camera": {"position": [0, 0, 3]},
        "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
        "objects": [{"type": "sphere", "shading": "gouraud", "tessellation": 6, "material": {"ks": 0.6, "shininess": 40}}],
        "render": {"max_error": 0.0314}})");
    if (verify) scene["render"]["verify"] = "full";
    return scene.dump();
}

// Each object's method and level, as the plan's JSON names them.
std::string drawnAs(const json& plan) {
    std::string drawn;
    for (const json& o : plan.value("objects", json::array())) {
        drawn += o.value("method", "-") + "/" + std::to_string(o.value("level", 0)) + " ";
    }
    return drawn;
}

json parsed(const HttpAnswer& answer) {
    json body = json::parse(answer.body, nullptr, false);
    EXPECT_FALSE(body.is_discarded()) << answer.body;
    return body.is_discarded() ? json::object() : body;
}

class VerifyHttpGLTest : public test::SharedServerTest<VerifyHttpGLTest> {
public:
    static std::vector<std::string> serverFlags() { return {"--workers", "1"}; }
};

TEST_F(VerifyHttpGLTest, CompareEscalatesAFrameOverItsBudgetUntilItMeetsIt) {
    // Unverified: the frame is over the budget, or this scene tests nothing.
    const HttpAnswer plain = server->render(overItsBudgetScene(false), "/v1/compare");
    ASSERT_EQ(plain.status, 200) << plain.body;
    const json unverified = parsed(plain);
    const double budget = json::parse(overItsBudgetScene(false))["render"]["max_error"].get<double>();
    ASSERT_GT(unverified["interior"]["max_error"].get<double>(), 2.0 * budget);
    EXPECT_FALSE(unverified.contains("verify"));

    const HttpAnswer answer = server->render(overItsBudgetScene(true), "/v1/compare");
    ASSERT_EQ(answer.status, 200) << answer.body;
    EXPECT_EQ(answer.header("content-type"), "application/json");
    const json body = parsed(answer);
    ASSERT_TRUE(body.contains("verify")) << answer.body;
    const json& verify = body["verify"];
    std::printf("[ verify   ] /v1/compare: %d frames, GL %.2f ms, reference %.1f ms, measured %.3g/255 (unverified %.3g/255)\n",
                verify.value("frames", 0), verify.value("gl_ms", 0.0), verify.value("reference_ms", 0.0),
                verify.value("measured_error", 1.0) * 255.0, unverified["interior"]["max_error"].get<double>() * 255.0);
    EXPECT_TRUE(verify.value("met", false)) << verify.dump();
    EXPECT_GE(verify.value("frames", 0), 2) << "the first frame was over the budget";
    EXPECT_EQ(verify.value("escalations", 0), verify.value("frames", 0) - 1);
    EXPECT_DOUBLE_EQ(verify.value("max_error", 0.0), budget);
    EXPECT_LE(verify.value("measured_error", 1.0), budget);
    EXPECT_GT(verify.value("reference_ms", 0.0), 0.0);
    EXPECT_NE(verify.value("header", "").find("met=true"), std::string::npos) << verify.dump();
    // The comparison is the last frame's: its interior max is what the loop
    // measured, and its plan the escalated one.
    EXPECT_DOUBLE_EQ(body["interior"]["max_error"].get<double>(), verify.value("measured_error", 1.0));
    EXPECT_NE(drawnAs(body["plan"]), drawnAs(unverified["plan"])) << "the loop changed nothing";
    // Server-Timing: render is every frame the loop drew.
    const std::string timing = answer.header("server-timing");
    for (const char* stage : {"parse;dur=", "queue;dur=", "render;dur=", "reference;dur="}) {
        EXPECT_NE(timing.find(stage), std::string::npos) << timing;
    }
    char expected[64];
    std::snprintf(expected, sizeof expected, "render;dur=%.3f", verify.value("gl_ms", 0.0));
    EXPECT_NE(timing.find(expected), std::string::npos) << timing << " vs gl_ms " << verify.value("gl_ms", 0.0);
}

// /v1/render takes the same path (the reference on the pool, then the frames
// on a GL worker): its header says what was measured.
TEST_F(VerifyHttpGLTest, RenderAnswersTheMeasuredErrorInItsHeader) {
    const HttpAnswer answer = server->render(overItsBudgetScene(true));
    ASSERT_EQ(answer.status, 200) << answer.body;
    EXPECT_EQ(answer.header("content-type"), "image/png");
    const std::string header = answer.header("phongd-verified-error");
    EXPECT_NE(header.find("met=true"), std::string::npos) << header;
    EXPECT_EQ(header.find("frames=1;"), std::string::npos) << "the first frame was over the budget: " << header;
    EXPECT_FALSE(server->render(overItsBudgetScene(false)).hasHeader("phongd-verified-error"));
}

TEST_F(VerifyHttpGLTest, ABadVerifyValueIs422AtItsField) {
    for (const char* path : {"/v1/compare", "/v1/render"}) {
        const HttpAnswer answer =
            server->render(R"({"objects": [{"type": "sphere"}], "render": {"verify": "yes"}})", path);
        EXPECT_EQ(answer.status, 422) << path << ": " << answer.body;
        EXPECT_EQ(answer.header("content-type"), "application/problem+json");
        const json body = parsed(answer);
        bool atVerify = false;
        for (const json& e : body.value("errors", json::array())) atVerify = atVerify || e.value("pointer", "") == "/render/verify";
        EXPECT_TRUE(atVerify) << path << ": " << answer.body;
    }
    // And nothing else changed: the next verified compare works.
    const HttpAnswer next = server->render(
        R"({"image": {"width": 32, "height": 32}, "objects": [{"type": "sphere"}], "render": {"verify": "full"}})",
        "/v1/compare");
    ASSERT_EQ(next.status, 200) << next.body;
    EXPECT_TRUE(parsed(next)["verify"].value("met", false)) << next.body;
}

// The reference is most of a verified job's cost: a scene whose reference
// could not finish in several times the deadline is refused before any
// work (422 at what makes it costly), and one that is only slow stops at the
// deadline (504) and frees the reference thread for the next request.
TEST(VerifyDeadlineHttpGLTest, AVerifiedJobIsAdmittedAndStoppedOnItsReference) {
    // 6 s, not less: the last request, a small verified compare, must fit its
    // deadline on a loaded 2-core machine too (at 1.5 s it once did not, at a
    // load of 4), so the slow scene is sized to overrun 6 s instead. One
    // reference thread: the last request's reference waits for the slow one's
    // thread, which it finds free only if the slow one stopped at its deadline.
    constexpr double kDeadlineMs = 6000.0;
    ServerProcess server({"--workers", "1", "--reference-threads", "1", "--deadline-ms", "6000"});
    // 67 million rays, each hit integrating an area light: many minutes.
    const HttpAnswer hopeless = server.render(R"({"objects": [{"type": "sphere"}], "lights": [{"type": "area"}],
        "render": {"verify": "full", "reference_samples": 16}})", "/v1/compare");
    EXPECT_EQ(hopeless.status, 422) << hopeless.body;
    EXPECT_NE(hopeless.body.find("/render/reference_samples"), std::string::npos) << hopeless.body;
    // 752² pixels × 16² rays on one reference thread: predicted under 3× the
    // deadline, so admitted, and over 2.5× it, so that it overruns the
    // deadline on a machine 2.5 times faster than the cost constants say. At
    // 512² (predicted 1.2× the deadline) it took 4.8 s of its 6 on a quiet
    // 2-core machine, and met the deadline; only other tests beside it made
    // it miss.
    const std::string slowScene = R"({"image": {"width": 752, "height": 752}, "objects": [{"type": "sphere"}],
        "render": {"verify": "full", "reference_samples": 16}})";
    ASSERT_TRUE(test::admittedAndOverrunning(slowScene, kDeadlineMs, 2.5));
    const HttpAnswer slow = server.render(slowScene, "/v1/compare");
    EXPECT_EQ(slow.status, 504) << slow.body;
    const HttpAnswer next = server.render(
        R"({"image": {"width": 32, "height": 32}, "objects": [{"type": "sphere"}], "render": {"verify": "full"}})",
        "/v1/compare");
    EXPECT_EQ(next.status, 200) << next.body;
}

}  // namespace
}  // namespace phongd
