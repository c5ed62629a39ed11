// Every glTF 2.0 and OBJ model of Debian's assimp-testmodels, sent as a user
// would send it: as a file set (the model and every file of its folder),
// through HTTP (multipart, one server) and through `phongd render` (a copy of
// its folder), each framed with "camera": {"fit": true}. Each is rendered or
// refused with a 422 (exit 2) whose words say why; none is refused for being
// more than one file, none answers a 5xx or crashes a process, and every
// rendered image has something on it. With PHONGD_CORPUS_TABLE set, the rows
// are written there as a markdown table (bench/asset_corpus.sh puts it into
// docs/assets.md).
#include "CliProcess.h"
#include "DecodedImage.h"
#include "ServerProcess.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace phongd {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kCorpus = PHONGD_ASSET_CORPUS;

std::string lowercase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

// The models: every .gltf, .glb and .obj under glTF2/ and OBJ/, in path order.
std::vector<fs::path> corpusModels() {
    std::vector<fs::path> models;
    for (const char* top : {"glTF2", "OBJ"}) {
        for (const auto& entry : fs::recursive_directory_iterator(kCorpus / top)) {
            const std::string extension = lowercase(entry.path().extension().string());
            if (entry.is_regular_file() && (extension == ".gltf" || extension == ".glb" || extension == ".obj")) {
                models.push_back(entry.path());
            }
        }
    }
    std::sort(models.begin(), models.end());
    return models;
}

std::string sceneFor(const std::string& name) {
    return R"({"image": {"width": 32, "height": 32}, "camera": {"fit": true},
  "lights": [{"type": "directional", "direction": [-1, -1, -2]}],
  "objects": [{"type": "mesh", "file": )" + json(name).dump() + "}]}";
}

// Pixels brighter than the black background.
int litPixels(const std::string& png) {
    const test::DecodedImage image = test::decodeImage(png.data(), png.size(), "png");
    if (!image.ok) return -1;
    int lit = 0;
    for (int y = 0; y < image.spec.height; ++y) {
        for (int x = 0; x < image.spec.width; ++x) {
            lit += image.at(x, y, 0) > 0.0f || image.at(x, y, 1) > 0.0f || image.at(x, y, 2) > 0.0f;
        }
    }
    return lit;
}

std::string readBinary(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

struct Row {
    std::string model;  // relative to the corpus
    int status = 0;     // HTTP
    std::string why;    // the first problem's detail, where refused
    int cliExit = -1;
    int lit = 0;  // HTTP image's lit pixels
};

std::string tableOf(const std::vector<Row>& rows) {
    int rendered = 0, refused = 0;
    for (const Row& row : rows) (row.status == 200 ? rendered : refused) += 1;
    std::ostringstream out;
    out << rows.size() << " models (every .gltf, .glb and .obj under glTF2/ and OBJ/ of assimp-testmodels), "
        << "each sent with every file of its folder, framed by `\"fit\": true`, 32×32: **" << rendered
        << " rendered, " << refused << " refused** (422 over HTTP, exit 2 from `phongd render`, alike for each).\n\n"
        << "| model | HTTP | CLI exit | lit pixels | why refused |\n|---|---|---|---|---|\n";
    for (const Row& row : rows) {
        std::string why = row.why;
        std::replace(why.begin(), why.end(), '|', '/');
        std::replace(why.begin(), why.end(), '\n', ' ');
        out << "| " << row.model << " | " << row.status << " | " << row.cliExit << " | "
            << (row.status == 200 ? std::to_string(row.lit) + "/1024" : "") << " | " << why << " |\n";
    }
    return out.str();
}

TEST(AssetCorpusGLTest, EveryModelRendersOrIsRefusedForAReasonNeverForItsOtherFiles) {
    ASSERT_TRUE(fs::is_directory(kCorpus / "glTF2")) << kCorpus << ": install assimp-testmodels (scripts/setup.sh)";
    const std::vector<fs::path> models = corpusModels();
    ASSERT_GT(models.size(), 50u);
    test::ServerProcess server({"--workers", "1"});
    const fs::path scratch = fs::temp_directory_path() / ("phongd-corpus-" + std::to_string(::getpid()));
    std::map<fs::path, fs::path> copies;  // a model's folder → its copy, for the CLI
    std::vector<Row> rows;
    for (const fs::path& model : models) {
        Row row;
        row.model = fs::relative(model, kCorpus).string();
        const std::string name = model.filename().string();
        const fs::path folder = model.parent_path();

        // HTTP: the scene and every file of the model's folder.
        fs::create_directories(scratch);
        const fs::path scene = scratch / "scene.json";
        std::ofstream(scene) << sceneFor(name);
        std::vector<std::string> arguments{"-F", "scene=@" + scene.string()};
        for (const auto& entry : fs::directory_iterator(folder)) {
            if (!entry.is_regular_file()) continue;
            arguments.push_back("-F");
            arguments.push_back(entry.path().filename().string() + "=@" + entry.path().string());
        }
        arguments.push_back(server.url("/v1/render"));
        const test::HttpAnswer answer = server.curl(arguments);
        row.status = answer.status;
        if (answer.status == 200) {
            row.lit = litPixels(answer.body);
        } else {
            const json problem = json::parse(answer.body, nullptr, false);
            if (!problem.is_discarded() && !problem.value("errors", json::array()).empty()) {
                row.why = problem["errors"][0].value("detail", "");
            } else if (!problem.is_discarded()) {
                row.why = problem.value("detail", "");
            }
        }

        // The CLI: a copy of the folder, the scene written into it.
        auto copy = copies.find(folder);
        if (copy == copies.end()) {
            const fs::path target = scratch / ("folder-" + std::to_string(copies.size()));
            fs::create_directories(target);
            for (const auto& entry : fs::directory_iterator(folder)) {
                if (entry.is_regular_file()) fs::copy_file(entry.path(), target / entry.path().filename());
            }
            copy = copies.emplace(folder, target).first;
        }
        const fs::path cliScene = copy->second / "phongd-corpus-scene.json";
        std::ofstream(cliScene) << sceneFor(name);
        row.cliExit = test::waitForPhongd(test::startPhongd({"render", cliScene.string(), "-o",
                                                             (scratch / "cli.png").string()},
                                                            "", (scratch / "cli.out").string(),
                                                            (scratch / "cli.err").string()));
        if (row.cliExit == 0) {
            EXPECT_GT(litPixels(readBinary(scratch / "cli.png")), 0) << row.model << ": the CLI's image is blank";
        }

        EXPECT_TRUE(row.status == 200 || row.status == 422) << row.model << ": HTTP " << row.status << " " << answer.body;
        // A refusal over a reference to another file (a uri, an mtllib, a
        // map_Kd) is right only where the corpus lacks that file
        // (glTF2/MissingBin): every file of the folder was sent.
        const bool aboutAnotherFile = row.why.find(".uri") != std::string::npos ||
                                      row.why.find("mtllib") != std::string::npos ||
                                      row.why.find("map_Kd") != std::string::npos;
        if (aboutAnotherFile) {
            const std::size_t named = row.why.find("names the file \"");
            ASSERT_NE(named, std::string::npos) << row.model << ": refused for a file of its set: " << row.why;
            const std::size_t start = named + 16;
            const std::string missing = row.why.substr(start, row.why.find('"', start) - start);
            EXPECT_FALSE(fs::exists(folder / missing)) << row.model << ": refused for a file of its set: " << row.why;
        }
        if (row.status == 200) {
            EXPECT_GT(row.lit, 0) << row.model << ": a blank image";
        }
        EXPECT_EQ(row.cliExit, row.status == 200 ? 0 : 2)
            << row.model << ": the CLI and HTTP disagree: " << readBinary(scratch / "cli.err");
        rows.push_back(row);
    }
    EXPECT_TRUE(server.alive());
    fs::remove_all(scratch);
    if (const char* table = std::getenv("PHONGD_CORPUS_TABLE")) std::ofstream(table) << tableOf(rows);
}

}  // namespace
}  // namespace phongd
