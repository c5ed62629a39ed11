// The random-scene generator of the error budget's property test
// (tests/RandomScenes.h): its scenes are valid, the same seed gives the same
// text, consecutive seeds cover every object kind and light type, and what
// it places is where the camera and the lights can see it.
#include "RandomScenes.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <set>

namespace phongd {
namespace {

using test::randomScene;

TEST(RandomScenesTest, EverySceneIsValidAndTheSeedFixesIt) {
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
        const test::RandomScene scene = randomScene(seed);
        SCOPED_TRACE(scene.summary());
        ParseResult parsed = parseScene(scene.json, Limits{});
        ASSERT_TRUE(parsed.ok()) << test::pointersOf(parsed);
        EXPECT_EQ(parsed.scene->objects.size(), scene.objectKinds.size());
        EXPECT_EQ(parsed.scene->lights.size(), scene.lightKinds.size());
        EXPECT_EQ(parsed.scene->render.shading, ShadingMethod::Auto);
        EXPECT_DOUBLE_EQ(parsed.scene->render.maxError, scene.budget);
        EXPECT_EQ(randomScene(seed).json, scene.json) << "the same seed must give the same scene";
    }
    EXPECT_NE(randomScene(1).json, randomScene(2).json);
}

TEST(RandomScenesTest, FiftyConsecutiveSeedsHoldEveryKindPair) {
    const std::size_t objects = test::kRandomObjectKinds.size(), lights = test::kRandomLightKinds.size();
    std::set<std::pair<std::string, std::string>> pairs;
    std::set<double> budgets;
    for (std::uint64_t seed = 1000; seed < 1000 + objects * lights; ++seed) {
        const test::RandomScene scene = randomScene(seed);
        pairs.emplace(scene.objectKinds[0], scene.lightKinds[0]);
        budgets.insert(scene.budget);
    }
    EXPECT_EQ(pairs.size(), objects * lights);
    EXPECT_EQ(budgets.size(), test::kRandomBudgets.size());
}

// An area light emits toward u × v (or its normal): each must face the
// objects, which lie about the origin, or its scenes would only be ambient.
TEST(RandomScenesTest, AreaLightsFaceTheObjects) {
    int areaLights = 0;
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
        Scene scene = test::sceneFrom(randomScene(seed).json);
        for (const Light& light : scene.lights) {
            const auto* area = std::get_if<AreaLight>(&light);
            if (!area) continue;
            ++areaLights;
            const glm::dvec3 emits = area->shape == AreaLight::Shape::Rect ? glm::cross(area->u, area->v)
                                                                     : area->normal;
            EXPECT_GT(glm::dot(emits, -area->center), 0.0) << "seed " << seed;
        }
    }
    EXPECT_GT(areaLights, 50);
}

TEST(RandomScenesTest, NamedSpotScenesAreValid) {
    EXPECT_EQ(test::sceneFrom(test::spotOverMeshQuadScene()).objects.size(), 1u);
    EXPECT_EQ(test::sceneFrom(test::spotOverPlaneScene()).objects.size(), 1u);
}

}  // namespace
}  // namespace phongd
