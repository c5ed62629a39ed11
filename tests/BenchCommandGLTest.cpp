// `phongd bench` as a user runs it: the real binary, a real scene, a CSV with
// every column docs/accuracy.md documents, a chart, progress lines, and
// Ctrl-C keeping the rows done.
#include "CliProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace phongd {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream stream(text);
    for (std::string line; std::getline(stream, line);) {
        if (!line.empty()) out.push_back(line);
    }
    return out;
}

// CSV fields of one line, quotes undone.
std::vector<std::string> csvFields(const std::string& line) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
            fields.back() += '"';
            ++i;
        } else if (c == '"') {
            quoted = !quoted;
        } else if (c == ',' && !quoted) {
            fields.emplace_back();
        } else {
            fields.back() += c;
        }
    }
    return fields;
}

// The column names of the table between the bench-columns markers of
// docs/accuracy.md: the first `code` of each row.
std::vector<std::string> documentedColumns() {
    const std::string doc = readFile(PHONGD_ACCURACY_DOC);
    const std::string begin = "<!-- bench-columns:begin -->", end = "<!-- bench-columns:end -->";
    const std::size_t from = doc.find(begin), to = doc.find(end);
    std::vector<std::string> names;
    if (from == std::string::npos || to == std::string::npos) return names;
    for (const std::string& line : lines(doc.substr(from + begin.size(), to - from - begin.size()))) {
        if (line.rfind("| `", 0) != 0) continue;
        names.push_back(line.substr(3, line.find('`', 3) - 3));
    }
    return names;
}

class BenchCommandGLTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_folder = fs::temp_directory_path() / ("phongd-bench-test-" + std::to_string(getpid()));
        fs::create_directories(m_folder);
        nlohmann::json scene = nlohmann::json::parse(readFile(PHONGD_TEXTBOOK_SCENE));
        scene["image"]["width"] = 64;
        scene["image"]["height"] = 64;
        std::ofstream(m_folder / "small.json") << scene.dump();
    }
    void TearDown() override { fs::remove_all(m_folder); }

    // Starts `phongd bench ARGS`, stderr to a file; returns the pid.
    pid_t start(const std::vector<std::string>& arguments) {
        std::vector<std::string> argv{"bench"};
        argv.insert(argv.end(), arguments.begin(), arguments.end());
        return test::startPhongd(argv, "", "/dev/null", (m_folder / "stderr.txt").string());
    }
    static int exitStatus(pid_t child) { return test::waitForPhongd(child); }
    int run(const std::vector<std::string>& arguments) { return exitStatus(start(arguments)); }
    std::string path(const std::string& name) const { return (m_folder / name).string(); }
    std::string stderrText() const { return readFile(m_folder / "stderr.txt"); }

    fs::path m_folder;
};

TEST_F(BenchCommandGLTest, CsvHasEveryDocumentedColumnAndARowPerRun) {
    const std::vector<std::string> documented = documentedColumns();
    ASSERT_GE(documented.size(), 15u) << "no column table between the bench-columns markers of docs/accuracy.md";

    ASSERT_EQ(run({path("small.json"), "--methods", "flat,phong,auto", "--levels", "4,16", "--budgets",
                   "0.5/255,8/255", "--repeat", "2", "--csv", path("out.csv"), "--chart", path("out.svg")}),
              0)
        << stderrText();
    const std::vector<std::string> csv = lines(readFile(path("out.csv")));
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(csvFields(csv[0]), documented) << "the CSV's header and docs/accuracy.md's table differ";
    // flat and phong at two levels, auto at two budgets.
    ASSERT_EQ(csv.size(), 1u + 2 * 2 + 2);

    const std::vector<std::string> header = csvFields(csv[0]);
    auto column = [&](const std::vector<std::string>& fields, const std::string& name) {
        const auto at = std::find(header.begin(), header.end(), name);
        return at == header.end() ? std::string("<no column " + name + ">") : fields[std::size_t(at - header.begin())];
    };
    int onFront = 0;
    for (std::size_t i = 1; i < csv.size(); ++i) {
        const std::vector<std::string> fields = csvFields(csv[i]);
        ASSERT_EQ(fields.size(), header.size()) << csv[i];
        EXPECT_EQ(column(fields, "scene"), "small");
        EXPECT_GT(std::stod(column(fields, "render_ms")), 0.0);
        EXPECT_GE(std::stod(column(fields, "frame_ms")), std::stod(column(fields, "render_ms")));
        EXPECT_GT(std::stoll(column(fields, "triangles")), 0);
        EXPECT_FALSE(column(fields, "gl_renderer").empty());
        EXPECT_FALSE(column(fields, "commit").empty());
        onFront += column(fields, "pareto") == "1";
    }
    EXPECT_GE(onFront, 1);
    // Flat at level 4 is far off (its polygon's edge inside the sphere); Phong at 16 much nearer.
    EXPECT_GT(std::stod(column(csvFields(csv[1]), "interior_max")), 0.2);
    EXPECT_EQ(column(csvFields(csv[3]), "method"), "phong");
    EXPECT_LT(std::stod(column(csvFields(csv[4]), "interior_mean")),
              std::stod(column(csvFields(csv[1]), "interior_mean")));
    EXPECT_EQ(column(csvFields(csv[5]), "budget"), "0.5/255");
    EXPECT_EQ(column(csvFields(csv[5]), "level"), "auto");

    const std::string svg = readFile(path("out.svg"));
    for (const char* text : {"<svg", "Pareto front", "budget 0.5/255", "budget 8/255", "flat", "phong",
                             "auto: the planner", "render time per frame", "interior max error", "small: "}) {
        EXPECT_NE(svg.find(text), std::string::npos) << text;
    }
    // Not a terminal: one plain progress line per run.
    const std::string err = stderrText();
    EXPECT_NE(err.find("phongd bench: 1/6 small flat/4: "), std::string::npos) << err;
    EXPECT_NE(err.find("phongd bench: 6/6 small auto budget 8/255: "), std::string::npos) << err;
    EXPECT_EQ(err.find('\r'), std::string::npos) << "a bar redrawn in place, though stderr is a file";
}

TEST_F(BenchCommandGLTest, CtrlCKeepsTheRowsDone) {
    std::vector<std::string> levels;
    std::string list;
    for (int level = 1; level <= 120; ++level) list += (list.empty() ? "" : ",") + std::to_string(level);
    const pid_t child = start({path("small.json"), "--methods", "flat,gouraud,phong", "--levels", list, "--repeat",
                               "3", "--csv", path("stopped.csv"), "--chart", path("stopped.svg")});
    // Wait for two rows, then interrupt as a terminal's Ctrl-C would.
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (lines(readFile(path("stopped.csv"))).size() < 3 && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(child, SIGINT);
    EXPECT_EQ(exitStatus(child), 130) << stderrText();
    const std::vector<std::string> csv = lines(readFile(path("stopped.csv")));
    EXPECT_GE(csv.size(), 3u);
    EXPECT_LT(csv.size(), 1u + 360u) << "the sweep ran to its end: the interrupt was not seen";
    EXPECT_TRUE(fs::exists(path("stopped.svg"))) << "the rows done are charted";
    EXPECT_FALSE(fs::exists(path("stopped.csv.partial")));
    EXPECT_NE(stderrText().find("stopped after"), std::string::npos) << stderrText();
}

TEST_F(BenchCommandGLTest, BadArgumentsAreRefusedBeforeAnyRun) {
    EXPECT_NE(run({path("small.json"), "--methods", "gouraud,best", "--csv", path("x.csv")}), 0);
    EXPECT_NE(run({path("small.json"), "--budgets", "2/256", "--csv", path("x.csv")}), 0);
    EXPECT_NE(run({path("small.json"), "--chart", path("x.pdf"), "--csv", path("x.csv")}), 0);
    EXPECT_NE(run({path("small.json"), "--levels", "0", "--csv", path("x.csv")}), 0);
    EXPECT_FALSE(fs::exists(path("x.csv")));
    std::ofstream(path("bad.json")) << R"({"objects": [{"type": "sphere", "radius": -1}]})";
    EXPECT_EQ(run({path("bad.json"), "--csv", path("x.csv")}), 2);
    EXPECT_NE(stderrText().find("/objects/0/radius"), std::string::npos) << stderrText();
    EXPECT_FALSE(fs::exists(path("x.csv")));
}

}  // namespace
}  // namespace phongd
