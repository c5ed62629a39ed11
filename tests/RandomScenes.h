#pragma once
// Seeded random scenes for the error budget's property test and its bench
// (tests/AutoPromiseGLTest.cpp, bench/AutoPromiseBench.cpp): valid scene JSON
// with every object kind, every light type, random materials and cameras that
// look at the objects, a budget of 0.5, 2 or 8 per 255, and everything else
// (method, level, area samples) left to "auto". Small images, so a case costs
// milliseconds.
//
// The same seed gives the same text on every machine: the generator draws its
// numbers from std::mt19937_64 (whose sequence the standard fixes) and maps
// them itself, not through std::uniform_*_distribution (whose mapping it does not).
#include <cstdint>
#include <string>
#include <vector>

namespace phongd::test {

// The kinds a random scene draws from, by the names its summary uses.
extern const std::vector<std::string> kRandomObjectKinds;  // sphere, box, …, mesh-glb, mesh-obj
extern const std::vector<std::string> kRandomLightKinds;   // point, directional, spot, area-rect, area-disk
extern const std::vector<double> kRandomBudgets;           // render.max_error: 0.5, 2 and 8 per 255

struct RandomSceneOptions {
    int width = 64;
    int height = 48;
};

struct RandomScene {
    std::uint64_t seed = 0;
    std::string json;                      // the scene, as a client would send it
    std::vector<std::string> objectKinds;  // per /objects/i
    std::vector<std::string> lightKinds;   // per /lights/i
    double budget = 0.0;                   // its render.max_error
    // One line: "seed 17: sphere,mesh-quad | spot,area-disk | 2/255".
    std::string summary() const;
};

// Scene `seed`. Its first object is kRandomObjectKinds[seed % count] and its
// first light kRandomLightKinds[(seed / objects) % count], so that any run of
// objects × lights consecutive seeds holds every pair; the rest is drawn.
RandomScene randomScene(std::uint64_t seed, const RandomSceneOptions& options = {});

// Two named scenes where a cone of light falls between a surface's vertices:
// a spot over a floor that is one two-triangle mesh quad, and the same spot
// over a plane. Budget 0.5/255, all on auto.
std::string spotOverMeshQuadScene(const RandomSceneOptions& options = {});
std::string spotOverPlaneScene(const RandomSceneOptions& options = {});

}  // namespace phongd::test
