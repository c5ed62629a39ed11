// What the command line says, as a user reads it: why a scene can't be read
// (the system's reason, the documented status, never an abort); the plan and
// every warning of a render on stderr; `phongd plan --text`; the help's
// wording; an environment variable named as such in its errors.
#include "CliProcess.h"

#include <gtest/gtest.h>

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace phongd {
namespace {

namespace fs = std::filesystem;

const char* const kTinySphere = R"({"image": {"width": 16, "height": 16}, "objects": [{"type": "sphere"}]})";

// A shininess-5000 highlight on a plane drawn with forced Gouraud shading at
// level 8: narrower than a triangle, so the plan warns that it may be lost.
const char* const kLostHighlight = R"({"image": {"width": 48, "height": 48},
    "camera": {"position": [0.3, 6, 8.2], "target": [0.3, 0, 0.2], "fov_y": 8}, "ambient": 1,
    "lights": [{"type": "point", "position": [0.3, 6, -7.8], "intensity": 1}],
    "objects": [{"type": "plane", "size": 4, "material": {"ka": 0.1, "kd": 0.4, "ks": 0.5, "shininess": 5000}}],
    "render": {"shading": "gouraud", "tessellation": 8}})";

// A budget no tessellation within the limits can meet.
const char* const kOverBudget = R"({"image": {"width": 64, "height": 64},
    "objects": [{"type": "sphere", "material": {"ks": 0.9, "shininess": 2000}}],
    "render": {"shading": "flat", "tessellation": "auto", "max_error": 1e-9}})";

class CliMessagesGLTest : public testing::Test {
protected:
    void SetUp() override {
        m_folder = fs::temp_directory_path() / ("phongd-cli-messages-" + std::to_string(getpid()));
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
    int run(const std::vector<std::string>& arguments) {
        return test::waitForPhongd(test::startPhongd(arguments, "", path("out"), path("err")));
    }
    std::string out() const { return read(path("out")); }
    std::string err() const { return read(path("err")); }

    fs::path m_folder;
};

// An environment variable set for one test, and unset after it (the phongd
// started meanwhile inherits it).
class ScopedVariable {
public:
    ScopedVariable(const char* name, const char* value) : m_name(name) { setenv(name, value, 1); }
    ~ScopedVariable() { unsetenv(m_name); }
    ScopedVariable(const ScopedVariable&) = delete;
    ScopedVariable& operator=(const ScopedVariable&) = delete;

private:
    const char* m_name;
};

// --- A scene that can't be read ---

TEST_F(CliMessagesGLTest, ADirectoryIsSixtySixWithTheReasonForEveryCommand) {
    const std::string folder = path("scenes");
    fs::create_directories(folder);
    for (const std::vector<std::string>& command : {std::vector<std::string>{"render", folder, "-o", path("x.png")},
                                                    std::vector<std::string>{"plan", folder},
                                                    std::vector<std::string>{"compare", folder}}) {
        EXPECT_EQ(run(command), 66) << command[0] << ": " << err();  // not 1006 (SIGABRT)
        EXPECT_EQ(err(), "phongd: cannot read " + folder + ": Is a directory\n") << command[0];
    }
    EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(CliMessagesGLTest, AnUnreadableSceneSaysWhy) {
    EXPECT_EQ(run({"render", path("missing.json"), "-o", path("x.png")}), 66);
    EXPECT_EQ(err(), "phongd: cannot read " + path("missing.json") + ": No such file or directory\n");
    // A path through a file, as a typo makes one.
    const std::string file = write("s.json", kTinySphere);
    EXPECT_EQ(run({"plan", file + "/x.json"}), 66);
    EXPECT_EQ(err(), "phongd: cannot read " + file + "/x.json: Not a directory\n");
    if (geteuid() == 0) GTEST_SKIP() << "root reads a file whatever its mode: the permission case needs another user";
    chmod(file.c_str(), 0);
    EXPECT_EQ(run({"render", file, "-o", path("x.png")}), 66);
    EXPECT_EQ(err(), "phongd: cannot read " + file + ": Permission denied\n");
}

TEST_F(CliMessagesGLTest, AnOutputThatCannotBeWrittenSaysWhyAndLeavesNothing) {
    const std::string folder = path("out-folder");
    fs::create_directories(folder);
    EXPECT_EQ(run({"render", write("s.json", kTinySphere), "-o", folder}), 73);
    EXPECT_NE(err().find("phongd: cannot write " + folder + ": Is a directory\n"), std::string::npos) << err();
    EXPECT_FALSE(fs::exists(folder + ".partial")) << "no partial file is left";
    EXPECT_EQ(run({"render", write("s.json", kTinySphere), "-o", path("no/such/folder/x.png")}), 73);
    EXPECT_NE(err().find(": No such file or directory\n"), std::string::npos) << err();
}

// --- The plan and its warnings ---

TEST_F(CliMessagesGLTest, RenderPrintsThePlanSummaryAndVerboseEachObject) {
    EXPECT_EQ(run({"render", write("s.json", kTinySphere), "-o", path("s.png")}), 0) << err();
    EXPECT_EQ(err().rfind("phongd: plan: max_error ", 0), 0u) << err();
    EXPECT_NE(err().find("1 object drawn"), std::string::npos) << err();
    EXPECT_EQ(err().find("object 0 (sphere)"), std::string::npos) << "per object only with -v: " << err();
    EXPECT_EQ(err().find("warning"), std::string::npos) << err();

    EXPECT_EQ(run({"render", write("s.json", kTinySphere), "-o", path("s.png"), "-v"}), 0) << err();
    EXPECT_NE(err().find("phongd:   object 0 (sphere): phong (chosen), level "), std::string::npos) << err();
}

TEST_F(CliMessagesGLTest, RenderAndCompareSayTheLostHighlightWarning) {
    const std::string scene = write("lost.json", kLostHighlight);
    EXPECT_EQ(run({"render", scene, "-o", path("lost.png")}), 0) << err();
    EXPECT_NE(err().find("phongd: warning: highlight narrower than a triangle at /objects/0"), std::string::npos)
        << err();
    EXPECT_EQ(run({"compare", scene}), 0) << err();
    EXPECT_NE(err().find("phongd: warning: highlight narrower than a triangle at /objects/0"), std::string::npos)
        << err();
}

TEST_F(CliMessagesGLTest, RenderSaysTheBudgetCannotBeMetAndNamesWhatTheSceneForced) {
    // The scene forces flat shading, the level is the planner's.
    EXPECT_EQ(run({"render", write("over.json", kOverBudget), "-o", path("over.png")}), 0) << err();
    EXPECT_NE(err().find("(over budget)"), std::string::npos) << err();
    EXPECT_NE(err().find("phongd: warning: max_error 1e-09 cannot be met: flat forced at /objects/0 predicts "),
              std::string::npos)
        << err();
    // Method and level forced.
    EXPECT_EQ(run({"render", write("lost.json", kLostHighlight), "-o", path("lost.png")}), 0) << err();
    EXPECT_NE(err().find("cannot be met: gouraud at level 8 forced at /objects/0 predicts "), std::string::npos)
        << err();
    // Nothing forced: the planner's best within the limits, and only then is it said so.
    std::string everyChoiceAuto = kOverBudget;
    everyChoiceAuto.replace(everyChoiceAuto.find("\"flat\""), 6, "\"auto\"");
    EXPECT_EQ(run({"render", write("auto.json", everyChoiceAuto), "-o", path("auto.png")}), 0) << err();
    EXPECT_NE(err().find("phongd: warning: max_error 1e-09 cannot be met within the limits: predicted "),
              std::string::npos)
        << err();
    EXPECT_NE(err().find("rendered the best they allow"), std::string::npos) << err();
}

TEST_F(CliMessagesGLTest, PlanTextIsForPeopleAndPlanJsonWarnsOnStderr) {
    const std::string scene = write("lost.json", kLostHighlight);
    EXPECT_EQ(run({"plan", "--text", scene}), 0) << err();
    EXPECT_EQ(out().rfind("plan: max_error ", 0), 0u) << out();
    EXPECT_NE(out().find("\n  object 0 (plane): gouraud, level 8, predicted "), std::string::npos) << out();
    EXPECT_NE(out().find("\nwarning: highlight narrower than a triangle at /objects/0"), std::string::npos) << out();
    EXPECT_EQ(out().find('{'), std::string::npos) << "no JSON: " << out();

    EXPECT_EQ(run({"plan", scene}), 0) << err();
    EXPECT_EQ(out().front(), '{') << out();
    EXPECT_NE(err().find("phongd: warning: highlight narrower than a triangle"), std::string::npos) << err();
}

// --- The help and the usage errors ---

TEST_F(CliMessagesGLTest, AnUnknownSubcommandIsNamed) {
    EXPECT_EQ(run({"rendr", "s.json"}), 64);
    EXPECT_NE(err().find("unknown subcommand \"rendr\""), std::string::npos) << err();
    EXPECT_EQ(err().find("A subcommand is required"), std::string::npos) << err();
}

TEST_F(CliMessagesGLTest, TheExitStatusesAreListedOnceAndTheBackendWithoutCliInternals) {
    EXPECT_EQ(run({"--help"}), 0);
    EXPECT_NE(out().find("64 bad usage"), std::string::npos) << out();
    for (const char* command : {"render", "compare", "bench", "serve"}) {
        EXPECT_EQ(run({command, "--help"}), 0) << command;
        EXPECT_EQ(out().find("64 bad usage"), std::string::npos) << command << ": " << out();
        EXPECT_NE(out().find("phongd --help"), std::string::npos) << command << " points to the list: " << out();
        EXPECT_NE(out().find("--backend auto|egl|osmesa"), std::string::npos) << command << ": " << out();
        EXPECT_EQ(out().find("->"), std::string::npos) << command << ": CLI11's enum map: " << out();
    }
}

TEST_F(CliMessagesGLTest, AnEnvironmentVariableIsNamedInItsError) {
    {
        const ScopedVariable port("PHONGD_PORT", "70000");
        EXPECT_EQ(run({"serve"}), 64);
        EXPECT_EQ(err().rfind("phongd: PHONGD_PORT: ", 0), 0u) << err();
        EXPECT_EQ(err().find("--port"), std::string::npos) << err();
        // Given on the command line, the flag is to blame (it wins over the variable).
        EXPECT_EQ(run({"serve", "--port", "70001"}), 64);
        EXPECT_NE(err().find("--port"), std::string::npos) << err();
        EXPECT_EQ(err().find("PHONGD_PORT"), std::string::npos) << err();
    }
    const ScopedVariable backend("PHONGD_BACKEND", "vulkan");
    EXPECT_EQ(run({"render", write("s.json", kTinySphere), "-o", path("s.png")}), 64);
    EXPECT_EQ(err().rfind("phongd: PHONGD_BACKEND", 0), 0u) << err();
}

TEST_F(CliMessagesGLTest, AnUnknownPhongdVariableIsWarnedAbout) {
    const ScopedVariable typo("PHONGD_WORKER", "2");
    EXPECT_EQ(run({"plan", write("s.json", kTinySphere)}), 0) << err();
    EXPECT_NE(err().find("phongd: warning: PHONGD_WORKER is not a phongd variable"), std::string::npos) << err();
    // A variable phongd reads is not warned about.
    const ScopedVariable known("PHONGD_WORKERS", "2");
    EXPECT_EQ(run({"plan", write("s.json", kTinySphere)}), 0);
    EXPECT_EQ(err().find("PHONGD_WORKERS "), std::string::npos) << err();
}

}  // namespace
}  // namespace phongd
