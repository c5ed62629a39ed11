// The error model (plan/ErrorModel.h) over seeded random scenes: a light
// added to a scene never lowers the predicted error of any object, at any
// method and level. Every term is a light's part summed over the lights or
// the largest over the elevations of such a sum, so a light can only add;
// one that overwrites or drops another light's part where it is computed
// breaks this at once. Planner only, no rendering.
#include "ErrorModel.h"
#include "Planner.h"
#include "RandomScenes.h"
#include "SceneParser.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace phongd {
namespace {

// The lights of the random scenes from `firstSeed` on, by kind: the first few
// of each (point, directional, spot, area-rect, area-disk) as JSON.
std::map<std::string, std::vector<nlohmann::json>> randomLightsOfEachKind(std::uint64_t firstSeed, std::size_t each) {
    std::map<std::string, std::vector<nlohmann::json>> lights;
    for (std::uint64_t seed = firstSeed; seed < firstSeed + 400; ++seed) {
        const test::RandomScene scene = test::randomScene(seed);
        const nlohmann::json text = nlohmann::json::parse(scene.json);
        for (std::size_t i = 0; i < scene.lightKinds.size(); ++i) {
            std::vector<nlohmann::json>& ofKind = lights[scene.lightKinds[i]];
            if (ofKind.size() < each) ofKind.push_back(text["lights"][i]);
        }
    }
    return lights;
}

Scene parsedOrFail(const nlohmann::json& json) {
    ParseResult result = parseScene(json.dump(), Limits{});
    EXPECT_TRUE(result.ok()) << json.dump();
    return *result.scene;
}

TEST(LightAddedTest, PredictedErrorNeverFallsWhenALightIsAdded) {
    const std::map<std::string, std::vector<nlohmann::json>> extra = randomLightsOfEachKind(90000, 3);
    ASSERT_EQ(extra.size(), test::kRandomLightKinds.size());
    const ShadingMethod methods[] = {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong};
    const int levels[] = {1, 3, 8, 24, 64};
    long compared = 0, raised = 0;
    for (std::uint64_t seed = 1000; seed < 1060; ++seed) {
        const test::RandomScene random = test::randomScene(seed);
        const nlohmann::json base = nlohmann::json::parse(random.json);
        const Scene without = parsedOrFail(base);
        for (const auto& [kind, lights] : extra) {
            for (const nlohmann::json& light : lights) {
                nlohmann::json added = base;
                added["lights"].push_back(light);
                const Scene with = parsedOrFail(added);
                for (std::size_t o = 0; o < with.objects.size(); ++o) {
                    const ObjectAtView before = describeObject(without, without.objects[o], 512);
                    const ObjectAtView after = describeObject(with, with.objects[o], 512);
                    if (!before.visible) continue;
                    for (ShadingMethod method : methods) {
                        for (int level : levels) {
                            const double was = predictObjectError(before, without.objects[o], method, level);
                            const double is = predictObjectError(after, with.objects[o], method, level);
                            ++compared;
                            raised += is > was;
                            // Relative rounding only: the same sums in another order.
                            ASSERT_GE(is, was * (1.0 - 1e-12))
                                << random.summary() << " + " << kind << " " << light.dump() << ": /objects/" << o << " at "
                                << toString(method) << " level " << level;
                        }
                    }
                }
            }
        }
    }
    EXPECT_GT(compared, 10000);
    // Not vacuous: most added lights raise the prediction.
    EXPECT_GT(raised, compared / 2);
}

}  // namespace
}  // namespace phongd
