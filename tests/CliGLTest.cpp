// The command line's habits: every documented exit status, exercised; the
// error line format; --version; the format from the output's extension.
#include "CliProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace phongd {
namespace {

namespace fs = std::filesystem;

const char* const kSphere = R"({"image": {"width": 16, "height": 16}, "objects": [{"type": "sphere"}]})";

class CliGLTest : public testing::Test {
protected:
    void SetUp() override {
        m_folder = fs::temp_directory_path() / ("phongd-cli-test-" + std::to_string(getpid()));
        fs::create_directories(m_folder);
    }
    void TearDown() override { fs::remove_all(m_folder); }

    std::string path(const std::string& name) const { return (m_folder / name).string(); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path(name)) << text;
        return path(name);
    }
    static std::string read(const std::string& file) {
        std::ifstream in(file, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }
    // Runs phongd ARGS (stdin from stdinText): its exit status; out and err kept.
    int run(const std::vector<std::string>& arguments, const std::string& stdinText = "") {
        const std::string in = write("stdin", stdinText);
        return test::waitForPhongd(test::startPhongd(arguments, in, path("out"), path("err")));
    }
    std::string out() const { return read(path("out")); }
    std::string err() const { return read(path("err")); }

    fs::path m_folder;
};

TEST_F(CliGLTest, ZeroWhenTheImageIsWritten) {
    EXPECT_EQ(run({"render", write("s.json", kSphere), "-o", path("s.png")}), 0) << err();
    EXPECT_EQ(read(path("s.png")).substr(1, 3), "PNG");
}

// `phongd compare` honours render.verify: a coarse Gouraud sphere with a
// highlight, far over 2/255 as given (64/255), is escalated until it meets the
// budget, and the answer is the last frame's, with what the loop did.
TEST_F(CliGLTest, CompareReportsTheVerifiedFrame) {
    const std::string coarse = R"({"image": {"width": 96, "height": 96}, "camera": {"position": [0, 0, 3]},
        "lights": [{"type": "point", "position": [2, 2, 2]}],
        "objects": [{"type": "sphere", "shading": "gouraud", "tessellation": 8, "material": {"ks": 0.5, "shininess": 40}}],
        "render": {"max_error": 0.00784)";
    ASSERT_EQ(run({"compare", write("plain.json", coarse + "}}")}), 0) << err();
    const nlohmann::json plain = nlohmann::json::parse(out());
    EXPECT_FALSE(plain.contains("verify"));
    ASSERT_GT(plain["interior"]["max_error"].get<double>(), 0.00784);

    ASSERT_EQ(run({"compare", write("verified.json", coarse + R"(, "verify": "full"}})")}), 0) << err();
    const nlohmann::json verified = nlohmann::json::parse(out());
    ASSERT_TRUE(verified.contains("verify")) << out();
    EXPECT_TRUE(verified["verify"]["met"].get<bool>());
    EXPECT_GE(verified["verify"]["escalations"].get<int>(), 1);
    EXPECT_EQ(verified["verify"]["frames"].get<int>(), verified["verify"]["escalations"].get<int>() + 1);
    // The comparison is the last frame's: its interior max is the loop's measurement.
    EXPECT_EQ(verified["interior"]["max_error"].get<double>(), verified["verify"]["measured_error"].get<double>());
    EXPECT_LE(verified["interior"]["max_error"].get<double>(), 0.00784);
    EXPECT_EQ(verified["plan"]["objects"][0]["method"], "phong");
    EXPECT_EQ(verified["verify"]["header"].get<std::string>().find("measured="), 0u);
}

TEST_F(CliGLTest, TwoForAnInvalidSceneWithOneLinePerProblem) {
    const std::string scene = write("bad.json", R"({"objects": [{"type": "sphere", "radius": -1, "center": [0, 0]}]})");
    EXPECT_EQ(run({"render", scene, "-o", path("x.png")}), 2);
    // SCENE: /pointer: detail, as the README documents it.
    EXPECT_NE(err().find(scene + ": /objects/0/radius: must be > 0\n"), std::string::npos) << err();
    EXPECT_NE(err().find(scene + ": /objects/0/center: "), std::string::npos) << err();
    EXPECT_FALSE(fs::exists(path("x.png")));
    // From standard input the scene is named <stdin>; malformed JSON gives its line and column.
    EXPECT_EQ(run({"render", "-", "-o", path("x.png")}, "{\n  \"objects\": [,]}"), 2);
    EXPECT_EQ(err().rfind("<stdin>:2:", 0), 0u) << err();
    // A key given twice is refused at its pointer.
    EXPECT_EQ(run({"plan", "-"}, R"({"render": {"shading": "flat", "shading": "phong"}})"), 2);
    EXPECT_NE(err().find("<stdin>: /render/shading: is given twice"), std::string::npos) << err();
}

// Every subcommand takes the limit flags `phongd serve` takes. A Gouraud
// plane under a near point light needs a fine grid for a tight budget; with
// --max-triangles 1000 the plan keeps under it: a plane at level L is 2·L²
// triangles (geometry/Tessellation.cpp).
TEST_F(CliGLTest, EveryCommandHonoursTheLimitFlags) {
    const std::string scene = write("plane.json", R"({"image": {"width": 256, "height": 256},
        "camera": {"position": [0, 3, 4], "target": [0, 0, 0]},
        "lights": [{"type": "point", "position": [0.5, 1.5, 0.5], "intensity": 1.2, "attenuation": [1, 0.2, 0.3]}],
        "objects": [{"type": "plane", "size": 5, "shading": "gouraud", "material": {"kd": 0.8, "ks": 0.4}}],
        "render": {"max_error": 0.002}})");
    auto plannedLevel = [&](const std::vector<std::string>& flags) {
        std::vector<std::string> arguments{"plan", scene};
        arguments.insert(arguments.end(), flags.begin(), flags.end());
        EXPECT_EQ(run(arguments), 0) << err();
        return nlohmann::json::parse(out()).at("objects").at(0).at("level").get<long long>();
    };
    const long long unlimited = plannedLevel({});
    ASSERT_GT(2 * unlimited * unlimited, 1000) << "the scene must need more than the cap for the test to mean anything";
    const long long capped = plannedLevel({"--max-triangles", "1000"});
    EXPECT_GE(capped, 1);
    EXPECT_LT(2 * capped * capped, 1000) << "level " << capped;
    EXPECT_EQ(run({"plan", "--max-triangles", "0", scene}), 64) << "the table's range: at least 1";

    // render and compare refuse a scene over a limit as the service would.
    EXPECT_EQ(run({"render", "--max-width", "8", write("s.json", kSphere), "-o", path("s.png")}), 2);
    EXPECT_NE(err().find("/image/width"), std::string::npos) << err();
    EXPECT_EQ(run({"compare", "--max-objects", "0", path("s.json")}), 2);
    EXPECT_NE(err().find("/objects"), std::string::npos) << err();
}

TEST_F(CliGLTest, SixtyFourForBadUsage) {
    EXPECT_EQ(run({"render", write("s.json", kSphere), "-o", path("s.png"), "--no-such-flag"}), 64);
    EXPECT_EQ(run({"render", write("s.json", kSphere)}), 64) << "-o is required";
    EXPECT_EQ(run({}), 64) << "a subcommand is required";
    EXPECT_EQ(run({"serve", "--port", "70000"}), 64);
}

TEST_F(CliGLTest, SixtySixForASceneThatCannotBeRead) {
    EXPECT_EQ(run({"render", path("missing.json"), "-o", path("x.png")}), 66);
    EXPECT_NE(err().find("cannot read"), std::string::npos) << err();
}

TEST_F(CliGLTest, SeventyWhenTheRenderFails) {
    // No such EGL device: no context, nothing rendered.
    EXPECT_EQ(run({"render", write("s.json", kSphere), "-o", path("x.png"), "--backend", "egl", "--egl-device", "99"}),
              70)
        << err();
    EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(CliGLTest, SeventyThreeWhenTheOutputCannotBeWritten) {
    EXPECT_EQ(run({"render", write("s.json", kSphere), "-o", path("no/such/folder/x.png")}), 73);
    EXPECT_NE(err().find("cannot write"), std::string::npos) << err();
}

TEST_F(CliGLTest, HelpListsTheExitStatusesAndVersionSaysTheBuild) {
    EXPECT_EQ(run({"--help"}), 0);
    for (const char* status : {"0 done", "2 invalid scene", "64 bad usage", "66 scene unreadable", "70 render failed",
                               "73 output not writable"}) {
        EXPECT_NE(out().find(status), std::string::npos) << status;
    }
    EXPECT_EQ(run({"--version"}), 0);
    EXPECT_EQ(out().rfind("phongd ", 0), 0u) << out();
    EXPECT_NE(out().find("(commit "), std::string::npos) << out();
}

TEST_F(CliGLTest, TheFormatFollowsTheOutputsNameWhereTheSceneSaysNone) {
    EXPECT_EQ(run({"render", write("s.json", kSphere), "-o", path("s.exr")}), 0) << err();
    EXPECT_EQ(read(path("s.exr")).substr(0, 4), std::string("\x76\x2f\x31\x01", 4)) << "not an OpenEXR file";
    EXPECT_EQ(run({"render", write("s.json", kSphere), "-o", path("S.PNG")}), 0) << err();
    EXPECT_EQ(read(path("S.PNG")).substr(1, 3), "PNG");
}

TEST_F(CliGLTest, AFormatThatDisagreesWithTheOutputsNameIsBadUsage) {
    const std::string png = write("png.json", R"({"image": {"width": 16, "height": 16, "format": "png"},
        "objects": [{"type": "sphere"}]})");
    EXPECT_EQ(run({"render", png, "-o", path("x.exr")}), 64);
    EXPECT_NE(err().find("/image/format is \"png\""), std::string::npos) << err();
    const std::string exr = write("exr.json", R"({"image": {"width": 16, "height": 16, "format": "exr"},
        "objects": [{"type": "sphere"}]})");
    EXPECT_EQ(run({"render", exr, "-o", path("x.png")}), 64);
    const std::string srgb = write("srgb.json", R"({"image": {"width": 16, "height": 16, "encoding": "srgb"},
        "objects": [{"type": "sphere"}]})");
    EXPECT_EQ(run({"render", srgb, "-o", path("x.exr")}), 64) << "EXR holds linear values only";
    EXPECT_EQ(run({"render", write("s.json", kSphere), "-o", path("x.jpg")}), 64);
    EXPECT_FALSE(fs::exists(path("x.exr")) || fs::exists(path("x.png")) || fs::exists(path("x.jpg")));
    // The scene decides where the name says nothing: standard output.
    EXPECT_EQ(run({"render", exr, "-o", "-"}), 0);
    EXPECT_EQ(out().substr(0, 4), std::string("\x76\x2f\x31\x01", 4));
}

}  // namespace
}  // namespace phongd
