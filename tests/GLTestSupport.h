#pragma once
// One GLRenderer per backend (and per program policy) for the whole test
// process: making a context and warming its programs costs about a second on llvmpipe.
#include "GLRenderer.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <utility>

namespace phongd::test {

// The renderers are destroyed when the tests end, not by a static destructor:
// by then Mesa's own exit handlers have run, and OSMesa would crash.
class GLRenderers : public testing::Environment {
public:
    static GLRenderer& get(Backend backend, bool specialise) {
        auto& slot = instances()[{backend, specialise}];
        if (!slot) {
            ContextOptions options;
            options.backend = backend;
            GLRendererOptions rendererOptions;
            rendererOptions.specialise = specialise;
            rendererOptions.warmUp = specialise;  // the general one is only compared against
            slot = std::make_unique<GLRenderer>(options, Limits{}, rendererOptions);
        }
        return *slot;
    }
    void TearDown() override { instances().clear(); }

private:
    static std::map<std::pair<Backend, bool>, std::unique_ptr<GLRenderer>>& instances() {
        static std::map<std::pair<Backend, bool>, std::unique_ptr<GLRenderer>> renderers;
        return renderers;
    }
};

inline GLRenderer& rendererFor(Backend backend, bool specialise = true) {
    static testing::Environment* const registered = testing::AddGlobalTestEnvironment(new GLRenderers);
    (void)registered;
    return GLRenderers::get(backend, specialise);
}

// The renderer that draws every scene with the general program, nothing
// culled: what specialised programs must agree with.
inline GLRenderer& generalRendererFor(Backend backend) { return rendererFor(backend, false); }

inline std::string backendName(const testing::TestParamInfo<Backend>& info) {
    return toString(info.param);
}

}  // namespace phongd::test
