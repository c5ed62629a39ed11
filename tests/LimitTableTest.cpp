// The limit table (api/LimitTable.h) against what it drives and what states
// it elsewhere: api/openapi.json states each limit's default at its paths,
// README.md's table names every flag and variable, and the scene digest's
// context holds the limits that change an image and no other.
#include "LimitTable.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#ifndef PHONGD_OPENAPI_DOCUMENT
#error "PHONGD_OPENAPI_DOCUMENT must name api/openapi.json"
#endif
#ifndef PHONGD_README
#error "PHONGD_README must name README.md"
#endif

namespace phongd {
namespace {

std::string fileText(const char* path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(LimitTableTest, TheOpenApiDocumentStatesEachDefaultAtItsPaths) {
    const nlohmann::ordered_json document = nlohmann::ordered_json::parse(fileText(PHONGD_OPENAPI_DOCUMENT));
    int paths = 0;
    for (const LimitDescriptor& limit : limitTable()) {
        for (const std::string& path : limit.schemaPaths) {
            const nlohmann::ordered_json::json_pointer pointer(path);
            ASSERT_TRUE(document.contains(pointer)) << limit.name << ": " << path << " is not in api/openapi.json";
            EXPECT_EQ(document.at(pointer).get<long long>(), limitValue(Limits{}, limit)) << limit.name << " at " << path;
            ++paths;
        }
    }
    EXPECT_GE(paths, 6);

    // Applied with other limits, each path holds the new value.
    Limits limits;
    limits.maxWidth = 100;
    limits.maxLights = 3;
    nlohmann::ordered_json served = document;
    applyLimitsToOpenApi(served, limits);
    EXPECT_EQ(served.at(nlohmann::ordered_json::json_pointer("/components/schemas/ImageOptions/properties/width/maximum")),
              100);
    EXPECT_EQ(served.at(nlohmann::ordered_json::json_pointer("/components/schemas/Scene/properties/lights/maxItems")), 3);
    EXPECT_EQ(served.at(nlohmann::ordered_json::json_pointer("/components/schemas/ImageOptions/properties/height/maximum")),
              4096);
}

TEST(LimitTableTest, TheReadmeTableNamesEveryFlagAndItsVariable) {
    std::ifstream readme(PHONGD_README);
    std::vector<std::string> rows;  // the lines of its tables
    for (std::string line; std::getline(readme, line);) {
        if (line.rfind("| `--", 0) == 0) rows.push_back(line);
    }
    ASSERT_FALSE(rows.empty());
    for (const LimitDescriptor& limit : limitTable()) {
        if (limit.flag.empty()) continue;
        // One row names both: | `--max-width`, `--max-height` | `PHONGD_MAX_WIDTH`, … | default |
        const bool named = std::any_of(rows.begin(), rows.end(), [&](const std::string& row) {
            return row.find("`" + limit.flag + "`") != std::string::npos &&
                   row.find("`" + limit.env + "`") != std::string::npos;
        });
        EXPECT_TRUE(named) << "no row of README.md's table names " << limit.flag << " and " << limit.env;
    }
}

TEST(LimitTableTest, EachRowIsWhole) {
    std::set<std::string> names, flags, envs;
    for (const LimitDescriptor& limit : limitTable()) {
        EXPECT_TRUE(names.insert(limit.name).second) << "two rows named " << limit.name;
        if (limit.flag.empty()) continue;
        EXPECT_TRUE(flags.insert(limit.flag).second) << limit.flag;
        EXPECT_TRUE(envs.insert(limit.env).second) << limit.env;
        EXPECT_FALSE(limit.help.empty()) << limit.flag;
        // The default is one of the flag's values.
        const long long value = limitValue(Limits{}, limit);
        if (limit.allowed.empty()) {
            EXPECT_GE(value, limit.minimum) << limit.flag;
            EXPECT_LE(value, limit.maximum) << limit.flag;
        } else {
            EXPECT_NE(std::find(limit.allowed.begin(), limit.allowed.end(), value), limit.allowed.end()) << limit.flag;
        }
    }
}

TEST(LimitTableTest, TheDigestContextHoldsTheLimitsThatChangeAnImage) {
    const std::string defaults = limitsDigestContext(Limits{});
    Limits fewerTriangles;
    fewerTriangles.maxTriangles = 1000;
    EXPECT_NE(limitsDigestContext(fewerTriangles), defaults) << "a triangle cap plans coarser levels";
    Limits fewerLevels;
    fewerLevels.maxTessellationLevel = 16;
    EXPECT_NE(limitsDigestContext(fewerLevels), defaults);
    Limits fewerSamples;
    fewerSamples.maxAreaLightSamples = 16;
    EXPECT_NE(limitsDigestContext(fewerSamples), defaults);
    // A scene valid under both widths is the same image under either.
    Limits narrower;
    narrower.maxWidth = 100;
    EXPECT_EQ(limitsDigestContext(narrower), defaults);
}

}  // namespace
}  // namespace phongd
