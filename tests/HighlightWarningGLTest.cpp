// The warning for a highlight narrower than the triangles that a forced
// method draws it with (docs/stability.md), through the real `phongd serve`:
// /v1/render says it in Phongd-Warning, /v1/compare in its plan's "warning";
// nothing is said where phongd chooses, or where Phong shading keeps the highlight.
#include "ServerProcess.h"
#include "SharedServerTest.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iterator>

#ifndef PHONGD_STABILITY_DIR
#error "PHONGD_STABILITY_DIR must name tests/stability"
#endif

namespace phongd {
namespace {

using nlohmann::json;
using test::HttpAnswer;

constexpr const char* kWarning = "highlight narrower than a triangle at /objects/0";

// A shininess-5000 highlight on a plane (the catalogue's gouraud-lost-highlight
// scene), small, with the given render options.
std::string lostHighlight(const json& render) {
    std::ifstream file(std::string(PHONGD_STABILITY_DIR) + "/gouraud_lost_highlight.json");
    json scene = json::parse(std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()));
    scene["image"]["width"] = 48;
    scene["image"]["height"] = 48;
    scene["render"] = render;
    return scene.dump();
}

class HighlightWarningGLTest : public test::SharedServerTest<HighlightWarningGLTest> {
public:
    static std::vector<std::string> serverFlags() { return {"--workers", "1"}; }
};

TEST_F(HighlightWarningGLTest, RenderWarnsWhereAForcedMethodCanLoseTheHighlight) {
    const HttpAnswer gouraud = server->render(lostHighlight({{"shading", "gouraud"}, {"tessellation", 8}}));
    ASSERT_EQ(gouraud.status, 200) << gouraud.body;
    EXPECT_NE(gouraud.header("phongd-warning").find(kWarning), std::string::npos) << gouraud.header("phongd-warning");
    EXPECT_NE(gouraud.header("phongd-warning").find("gouraud at level 8"), std::string::npos);

    // Flat at a coarser forced level too.
    const HttpAnswer flat = server->render(lostHighlight({{"shading", "flat"}, {"tessellation", 4}}));
    EXPECT_NE(flat.header("phongd-warning").find(kWarning), std::string::npos) << flat.header("phongd-warning");
}

TEST_F(HighlightWarningGLTest, NothingIsSaidWhereTheHighlightIsKept) {
    // Phong at the same level evaluates the highlight at every pixel.
    const HttpAnswer phong = server->render(lostHighlight({{"shading", "phong"}, {"tessellation", 8}}));
    ASSERT_EQ(phong.status, 200) << phong.body;
    EXPECT_FALSE(phong.hasHeader("phongd-warning")) << phong.header("phongd-warning");
    // "auto": the planner draws the plane with Phong, which keeps it.
    const HttpAnswer chosen = server->render(lostHighlight(json::object()));
    ASSERT_EQ(chosen.status, 200) << chosen.body;
    EXPECT_FALSE(chosen.hasHeader("phongd-warning")) << chosen.header("phongd-warning");
    // Gouraud fine enough that a triangle is narrower than the highlight (the
    // budget's own warning may remain: Gouraud still errs on its flanks).
    const HttpAnswer fine = server->render(lostHighlight({{"shading", "gouraud"}, {"tessellation", 256}}));
    ASSERT_EQ(fine.status, 200) << fine.body;
    EXPECT_EQ(fine.header("phongd-warning").find("highlight narrower"), std::string::npos)
        << fine.header("phongd-warning");
}

TEST_F(HighlightWarningGLTest, CompareSaysItInThePlan) {
    const HttpAnswer answer = server->curl({"-X", "POST", "-H", "Content-Type: application/json", "--data-binary",
                                            lostHighlight({{"shading", "gouraud"}, {"tessellation", 8}}),
                                            server->url("/v1/compare")});
    ASSERT_EQ(answer.status, 200) << answer.body;
    const json body = json::parse(answer.body);
    EXPECT_NE(body["plan"].value("warning", "").find(kWarning), std::string::npos) << body["plan"].dump();
}

}  // namespace
}  // namespace phongd
