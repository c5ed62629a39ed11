#pragma once
// One method, one level and one area-light sample count for a whole scene:
// the fixed settings the benches weigh auto's plan against.
#include "Scene.h"

#include <variant>

namespace phongd::bench {

// Every object's own method and level dropped; `samples` for every area light.
inline Scene withFixedSetting(Scene scene, ShadingMethod method, int level, int samples) {
    scene.render.shading = method;
    scene.render.tessellation = level;
    for (Object& o : scene.objects) {
        o.shading.reset();
        o.tessellation.reset();
    }
    for (Light& light : scene.lights) {
        if (auto* area = std::get_if<AreaLight>(&light)) area->samples = samples;
    }
    return scene;
}

}  // namespace phongd::bench
