// The stability catalogue (tests/stability/catalogue.json, docs/stability.md):
// scenes where a shading method fails, or where floating point once did, each
// with runs that force a method (and a tessellation level) and the interior
// error against the reference each run must stay within, on both backends.
//
// The catalogue is read when the tests are listed, so a case is a scene file
// and an entry: no code. Every run renders as a client asking for "exr" gets
// it; the EXR must hold no NaN or Inf and nothing outside [0, 1]; its interior
// mean and max error against the reference must be within the run's bound; and
// where the run names expect_warning, the plan's warning (Phongd-Warning)
// must contain it.
#include "DecodedImage.h"
#include "GLTestSupport.h"
#include "ImageCompare.h"
#include "ImageEncoder.h"
#include "PlanJson.h"
#include "SceneComparison.h"
#include "TestSupport.h"
#include "ReferenceRenderer.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>

#ifndef PHONGD_STABILITY_DIR
#error "PHONGD_STABILITY_DIR must name tests/stability"
#endif

namespace phongd {
namespace {

using nlohmann::json;

std::string readFile(const std::string& path) {
    std::ifstream file(path);
    return file ? std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()) : std::string();
}

const std::string kDirectory = PHONGD_STABILITY_DIR;

// The catalogue, or (when it cannot be read) one entry holding the reason,
// so that the listing still works and a test says what is wrong.
struct CatalogueCase {
    std::string id;
    json entry;
    std::string unreadable;  // non-empty: the catalogue itself is broken
};

std::vector<CatalogueCase> loadCatalogue() {
    const std::string text = readFile(kDirectory + "/catalogue.json");
    json catalogue = json::parse(text, nullptr, false);
    if (catalogue.is_discarded() || !catalogue.contains("cases") || !catalogue["cases"].is_array()) {
        return {{"catalogue_unreadable", json(), kDirectory + "/catalogue.json is not JSON with a \"cases\" array"}};
    }
    std::vector<CatalogueCase> cases;
    for (const json& entry : catalogue["cases"]) {
        cases.push_back({entry.value("id", std::string("missing_id")), entry, ""});
    }
    return cases;
}

// gtest names the case by its id in failure messages.
void PrintTo(const CatalogueCase& c, std::ostream* out) { *out << c.id; }

const std::vector<CatalogueCase>& catalogue() {
    static const std::vector<CatalogueCase> cases = loadCatalogue();
    return cases;
}

// A test name from an id: gtest allows letters, digits and underscores.
std::string testName(const std::string& id) {
    std::string name = id;
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
}

// The run in a few words, for failure messages and the recorded properties.
std::string runLabel(const json& run) {
    std::string label = run.value("shading", std::string("auto"));
    if (run.contains("tessellation")) label += "/" + run["tessellation"].dump();
    if (run.contains("set")) label += " " + run["set"].dump();
    return label;
}

// Every entry has what docs/stability.md and bench/stability_catalogue.sh read.
TEST(StabilityCatalogueTest, EveryEntryIsComplete) {
    const std::regex kebab("[a-z0-9]+(-[a-z0-9]+)*");
    const std::set<std::string> kinds = {"method", "numeric"};
    const std::set<std::string> outcomes = {"avoids", "fixes", "warns", "limit"};
    std::set<std::string> ids;
    for (const CatalogueCase& c : catalogue()) {
        ASSERT_TRUE(c.unreadable.empty()) << c.unreadable;
        SCOPED_TRACE(c.id);
        const json& e = c.entry;
        EXPECT_TRUE(std::regex_match(c.id, kebab)) << "id must be kebab-case";
        EXPECT_TRUE(ids.insert(c.id).second) << "id is not unique";
        EXPECT_TRUE(kinds.count(e.value("kind", std::string())));
        EXPECT_TRUE(outcomes.count(e.value("phongd_does", std::string())));
        EXPECT_FALSE(e.value("title", std::string()).empty());
        EXPECT_FALSE(e.value("why", std::string()).empty());
        EXPECT_FALSE(readFile(kDirectory + "/" + e.value("scene", std::string())).empty()) << "scene file";
        ASSERT_TRUE(e.contains("runs") && e["runs"].is_array() && !e["runs"].empty());
        for (const json& run : e["runs"]) {
            EXPECT_TRUE(run.contains("shading")) << run.dump();
            ASSERT_TRUE(run.contains("bound") && run["bound"].contains("interior_mean") &&
                        run["bound"].contains("interior_max"))
                << run.dump();
            EXPECT_FALSE(run.value("bound_why", std::string()).empty()) << run.dump();
            if (run.contains("set")) {
                ASSERT_TRUE(run["set"].is_object()) << run.dump();
                for (const auto& [pointer, value] : run["set"].items()) {
                    EXPECT_TRUE(!pointer.empty() && pointer.front() == '/') << "not a JSON Pointer: " << pointer;
                }
            }
        }
    }
}

// The scene as the run asks for it: what its "set" sets (JSON Pointer ->
// value), its shading and tessellation, as EXR.
Scene sceneForRun(const json& scene, const json& run) {
    json overridden = scene;
    if (run.contains("set")) {
        for (const auto& [pointer, value] : run["set"].items()) overridden[json::json_pointer(pointer)] = value;
    }
    overridden["render"]["shading"] = run.value("shading", std::string("auto"));
    overridden["render"]["tessellation"] = run.contains("tessellation") ? run["tessellation"] : json("auto");
    overridden["image"]["format"] = "exr";
    return test::sceneFrom(overridden.dump());
}

// What a client would decode: every value finite and within [0, 1].
void expectFiniteAndInRange(const Image& image, const ImageOptions& options) {
    const EncodedImage encoded = encodeImage(image, options);
    ASSERT_EQ(encoded.contentType, "image/x-exr");
    const test::DecodedImage decoded = test::decodeImage(encoded.bytes.data(), encoded.bytes.size(), "exr");
    ASSERT_TRUE(decoded.ok);
    ASSERT_EQ(decoded.spec.width, image.width);
    long long nonFinite = 0, outside = 0;
    for (float v : decoded.pixels) {
        if (!std::isfinite(v)) ++nonFinite;
        else if (v < 0.0f || v > 1.0f) ++outside;
    }
    EXPECT_EQ(nonFinite, 0) << "NaN or Inf values in the EXR";
    EXPECT_EQ(outside, 0) << "values outside [0, 1] in the EXR";
}

class StabilityGLTest : public testing::TestWithParam<CatalogueCase> {};

TEST_P(StabilityGLTest, EveryRunStaysWithinItsBoundOnBothBackends) {
    const CatalogueCase& c = GetParam();
    ASSERT_TRUE(c.unreadable.empty()) << c.unreadable;
    const json scene = json::parse(readFile(kDirectory + "/" + c.entry.value("scene", std::string())), nullptr, false);
    ASSERT_FALSE(scene.is_discarded()) << c.entry.value("scene", std::string()) << " is not JSON";
    ASSERT_TRUE(c.entry.contains("runs") && c.entry["runs"].is_array());

    // One reference for every run: it depends on neither method nor level,
    // nor on what a run may set (area-light samples, MSAA: the GL path's alone).
    const Scene referenceScene = sceneForRun(scene, json::object());
    const ReferenceFrame reference = renderReference(referenceScene);
    const std::vector<bool> mask = reference.silhouetteMask();

    int index = 0;
    for (const json& run : c.entry["runs"]) {
        const std::string label = runLabel(run);
        const double boundMean = run["bound"].value("interior_mean", 0.0);
        const double boundMax = run["bound"].value("interior_max", 0.0);
        const Scene s = sceneForRun(scene, run);
        for (Backend backend : {Backend::Egl, Backend::OsMesa}) {
            SCOPED_TRACE(label + " on " + toString(backend));
            GLRenderer& renderer = test::rendererFor(backend);
            Comparison comparison;
            comparison.methodImage = renderer.render(s, Readback::Float);
            comparison.plan = renderer.lastPlan();
            expectFiniteAndInRange(comparison.methodImage, s.image);
            measureAgainstReference(comparison, reference);
            const CompareMetrics& interior = comparison.interior;
            ASSERT_GT(interior.pixels, 200) << "almost no interior to measure";

            // In the XML/JSON report (--gtest_output), for the docs' table
            // (bench/stability_catalogue.sh) and for refitting bounds.
            const std::string key = "run" + std::to_string(index) + "_" + toString(backend);
            RecordProperty(key + "_mean", std::to_string(interior.meanError));
            RecordProperty(key + "_max", std::to_string(interior.maxError));
            // Every pixel, silhouettes included: where MSAA does its work.
            RecordProperty(key + "_all_mean", std::to_string(comparison.all.meanError));
            RecordProperty(key + "_all_max", std::to_string(comparison.all.maxError));
            RecordProperty(key + "_plan", comparison.plan.header());
            const std::string warning = planWarning(comparison.plan);
            RecordProperty(key + "_warning", warning);

            EXPECT_LE(interior.meanError, boundMean) << "interior mean";
            EXPECT_LE(interior.maxError, boundMax)
                << "interior max, worst at (" << interior.worstX << ", " << interior.worstRow << ")";
            if (run.contains("expect_warning")) {
                const std::string expected = run["expect_warning"].get<std::string>();
                EXPECT_NE(warning.find(expected), std::string::npos)
                    << "Phongd-Warning \"" << warning << "\" lacks \"" << expected << "\"";
            }
        }
        ++index;
    }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, StabilityGLTest, testing::ValuesIn(catalogue()),
                         [](const testing::TestParamInfo<CatalogueCase>& p) { return testName(p.param.id); });

}  // namespace
}  // namespace phongd
