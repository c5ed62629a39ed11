// The parse's budget: a scene's JSON, its base64 and its mesh files stop at
// the request's deadline, or when the client goes away, within one stride of
// counted work; and a glTF's data: buffers are refused, before they are
// decoded, where they hold far more than the asset's accessors read.
#include "BudgetedChars.h"
#include "BudgetedObjReader.h"
#include "GltfBufferUse.h"
#include "GltfLoader.h"
#include "MeshFileWriters.h"
#include "SceneParser.h"
#include "TestSupport.h"
#include "WorkBudget.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace phongd {
namespace {

using test::jsonString;
using test::pointersOf;

using Clock = WorkBudget::Clock;

// Many more units of work than one stride: every line is one for the OBJ
// passes, every number one for the JSON reader.
std::string manyFacesObj(int faces) {
    std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < faces; ++i) obj += "f 1 2 3\n";
    return R"({"objects": [{"type": "mesh", "obj": )" + jsonString(obj) + "}]}";
}

std::string manyNumbersInline(int triangles) {
    std::string positions, indices;
    for (int i = 0; i < triangles; ++i) {
        positions += std::string(i ? "," : "") + "0,0,0,1,0,0,0,1,0";
        const int b = 3 * i;
        indices += std::string(i ? "," : "") + std::to_string(b) + "," + std::to_string(b + 1) + "," + std::to_string(b + 2);
    }
    return R"({"objects": [{"type": "mesh", "positions": [)" + positions + R"(], "indices": [)" + indices + "]}]}";
}

// Parses text under budget; the reason it stopped, or nullopt if it finished.
std::optional<WorkBudgetSpent::Reason> parseUnder(WorkBudget& budget, const std::string& text) {
    WorkBudget::Scope scope(budget);
    try {
        parseScene(text, Limits{});
    } catch (const WorkBudgetSpent& spent) {
        return spent.reason;
    }
    return std::nullopt;
}

TEST(WorkBudget, APassedDeadlineStopsTheJsonReaderAtItsFirstStride) {
    WorkBudget budget(Clock::now() - std::chrono::milliseconds(1), nullptr);
    EXPECT_EQ(parseUnder(budget, manyNumbersInline(20'000)), WorkBudgetSpent::Reason::Deadline);
    // 180,000 numbers to read; stopped at the first look at the clock.
    EXPECT_EQ(budget.checks(), WorkBudget::kStride);
}

// Units counted many at once (an inline mesh's numbers, 64 at a time) are
// counted as that many single units: the clock is read at the same unit, the
// stride's last, and a budget spent stops there.
TEST(WorkBudget, UnitsCountedAtOnceCountAsSingleUnits) {
    WorkBudget single(Clock::now() - std::chrono::milliseconds(1), nullptr);
    WorkBudget batched(Clock::now() - std::chrono::milliseconds(1), nullptr);
    std::uint64_t singleUnits = 0, batchedUnits = 0;  // checks that returned
    try {
        for (; singleUnits < 10 * WorkBudget::kStride; ++singleUnits) single.check();  // bounded: a bug must not hang
    } catch (const WorkBudgetSpent&) {
    }
    try {
        batched.check(3);  // off the stride's grid, then in batches across its end
        for (; batchedUnits < 10 * WorkBudget::kStride; batchedUnits += 100) batched.check(100);
    } catch (const WorkBudgetSpent&) {
    }
    EXPECT_EQ(single.checks(), WorkBudget::kStride);
    EXPECT_EQ(batched.checks(), WorkBudget::kStride);
    EXPECT_EQ(singleUnits, WorkBudget::kStride - 1);
    // Once spent, spent: the next batch throws at once and counts nothing.
    EXPECT_THROW(batched.check(5), WorkBudgetSpent);
    EXPECT_EQ(batched.checks(), WorkBudget::kStride);

    WorkBudget ample(Clock::now() + std::chrono::hours(1), nullptr);
    ample.check(3 * WorkBudget::kStride + 17);
    EXPECT_EQ(ample.checks(), 3 * WorkBudget::kStride + 17);
}

TEST(WorkBudget, APassedDeadlineStopsTheObjPassesAtTheirFirstStride) {
    WorkBudget budget(Clock::now() - std::chrono::milliseconds(1), nullptr);
    // The JSON holds a handful of values; the 100,000 lines are the OBJ passes' work.
    EXPECT_EQ(parseUnder(budget, manyFacesObj(100'000)), WorkBudgetSpent::Reason::Deadline);
    EXPECT_EQ(budget.checks(), WorkBudget::kStride);
}

// tinyobjloader's own line loop, reached directly: its istream must not take
// the budget's exception for the end of the text and return half a mesh.
TEST(WorkBudget, APassedDeadlineStopsTinyobjloadersLineLoop) {
    std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 200'000; ++i) obj += "f 1 2 3\n";  // 1.6 MB: over 6,000 refills of 256 bytes
    WorkBudget budget(Clock::now() - std::chrono::milliseconds(1), nullptr);
    WorkBudget::Scope scope(budget);
    BudgetedObjReader reader;
    EXPECT_THROW(reader.parse(obj, /*materials*/ nullptr, true), WorkBudgetSpent);
    EXPECT_EQ(budget.checks(), WorkBudget::kStride);
}

// nlohmann's lexer reads a whole string inside itself, with no SAX event in
// between: a mesh file is one string, up to the body limit. Its bytes are
// units of work too (BudgetedChars.h), 256 a unit.
TEST(WorkBudget, APassedDeadlineStopsTheLexingOfOneLongString) {
    const std::string text = R"({"objects": [{"type": "sphere"}], "note": ")" + std::string(4 << 20, 'a') + "\"}";
    WorkBudget budget(Clock::now() - std::chrono::milliseconds(1), nullptr);
    EXPECT_EQ(parseUnder(budget, text), WorkBudgetSpent::Reason::Deadline);
    // 16,384 units of 256 bytes in the string; stopped at the first look at the clock.
    EXPECT_EQ(budget.checks(), WorkBudget::kStride);
}

TEST(WorkBudget, ALongStringIsCountedByItsBytes) {
    const std::string text = R"({"objects": [{"type": "sphere"}], "note": ")" + std::string(4 << 20, 'a') + "\"}";
    WorkBudget budget(Clock::now() + std::chrono::hours(1), nullptr);
    EXPECT_EQ(parseUnder(budget, text), std::nullopt);
    EXPECT_GE(budget.checks(), (4u << 20) / BudgetedChars::kBytesPerUnit);
}

// The pass over a glTF's own JSON (before tinygltf reads it) likewise: here a
// 4 MiB name of its mesh, reached through the loader directly.
TEST(WorkBudget, APassedDeadlineStopsThePassOverAGltfsJson) {
    tinygltf::Model model = test::gltfModel(test::unitCube());
    model.meshes[0].name = std::string(4 << 20, 'a');
    const std::string gltf = test::gltfTextOf(model);
    WorkBudget budget(Clock::now() - std::chrono::milliseconds(1), nullptr);
    WorkBudget::Scope scope(budget);
    EXPECT_THROW(loadGltf(gltf, Limits{}), WorkBudgetSpent);
    EXPECT_EQ(budget.checks(), WorkBudget::kStride);
}

// tinyobjloader turns a group's faces into its shape with no read of the text
// (so no look at the budget) in between: a long group is split, every
// BudgetedObjReader::facesPerGroup() faces, and nothing else changes.
TEST(WorkBudget, ALongObjGroupIsSplitBeforeTinyobjloaderExportsItWhole) {
    const int faces = 150'000;
    std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\ng one\n";
    const char* corners[3] = {"1 2 3", "2 3 1", "3 1 2"};
    for (int i = 0; i < faces; ++i) obj += std::string(i % 2 ? " \tf " : "f ") + corners[i % 3] + "\r\n";
    BudgetedObjReader reader;
    ASSERT_TRUE(reader.parse(obj, nullptr, true)) << reader.Error();
    std::size_t total = 0, largest = 0;
    std::vector<int> firstCorners;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        total += shape.mesh.num_face_vertices.size();
        largest = std::max(largest, shape.mesh.num_face_vertices.size());
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            firstCorners.push_back(shape.mesh.indices[3 * f].vertex_index);
        }
    }
    EXPECT_EQ(total, std::size_t(faces));
    EXPECT_LE(largest, BudgetedObjReader::facesPerGroup());
    ASSERT_EQ(firstCorners.size(), std::size_t(faces));
    for (int i = 0; i < faces; ++i) ASSERT_EQ(firstCorners[std::size_t(i)], i % 3) << "face " << i;
}

TEST(WorkBudget, ASpentBudgetStaysSpent) {
    WorkBudget budget(Clock::now() - std::chrono::milliseconds(1), nullptr);
    for (std::uint64_t i = 1; i < WorkBudget::kStride; ++i) budget.check();
    EXPECT_THROW(budget.check(), WorkBudgetSpent);
    // A caller that caught it (an istream, say) gets it again at the next unit.
    EXPECT_THROW(budget.check(), WorkBudgetSpent);
}

TEST(WorkBudget, AClientThatLeftStopsTheParse) {
    int asked = 0;
    WorkBudget budget(Clock::now() + std::chrono::hours(1), [&] { return ++asked > 0; });
    EXPECT_EQ(parseUnder(budget, manyFacesObj(100'000)), WorkBudgetSpent::Reason::ClientGone);
    EXPECT_EQ(asked, 1);
    EXPECT_EQ(budget.checks(), WorkBudget::kStride);
}

TEST(WorkBudget, AParseWithinItsBudgetCountsItsWorkAndFinishes) {
    int asked = 0;
    WorkBudget budget(Clock::now() + std::chrono::hours(1), [&] { return ++asked < 0; });
    const std::string text = manyFacesObj(100'000);
    WorkBudget::Scope scope(budget);
    const ParseResult result = parseScene(text, Limits{});
    ASSERT_TRUE(result.ok()) << pointersOf(result);
    // At least a unit per line in each OBJ pass and per corner: the stride is looked at often.
    EXPECT_GE(budget.checks(), 3u * 100'000u);
    EXPECT_GE(asked, 1);
}

TEST(WorkBudget, AScopeEndsWithItsBlock) {
    WorkBudget budget(Clock::now() - std::chrono::milliseconds(1), nullptr);
    EXPECT_EQ(parseUnder(budget, manyFacesObj(10'000)), WorkBudgetSpent::Reason::Deadline);
    // Its scope has ended: the next parse on this thread has no budget.
    EXPECT_TRUE(parseScene(manyFacesObj(10'000), Limits{}).ok());
    EXPECT_EQ(budget.checks(), WorkBudget::kStride);
}

// --- glTF: declared buffers against the bytes the accessors use -------------

std::string gltfSceneWithUnusedBytes(std::size_t unused) {
    tinygltf::Model model = test::gltfModel(test::unitCube());
    model.buffers[0].data.resize(model.buffers[0].data.size() + unused, 0);
    return R"({"objects": [{"type": "mesh", "gltf": ")" + encodeBase64(test::gltfTextOf(model)) + "\"}]}";
}

TEST(WorkBudget, AGltfDataBufferFarLargerThanItsUseIsRefusedAtItsField) {
    const ParseResult result = parseScene(gltfSceneWithUnusedBytes(kGltfUnusedBufferSlack + 4096), Limits{});
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.problems.size(), 1u) << pointersOf(result);
    EXPECT_EQ(result.problems[0].pointer, "/objects/0/gltf");
    EXPECT_NE(result.problems[0].detail.find("buffers[0] holds"), std::string::npos) << result.problems[0].detail;
}

TEST(WorkBudget, AGltfDataBufferWithinTheSlackIsRead) {
    const ParseResult result = parseScene(gltfSceneWithUnusedBytes(kGltfUnusedBufferSlack / 2), Limits{});
    EXPECT_TRUE(result.ok()) << pointersOf(result);
}

}  // namespace
}  // namespace phongd
