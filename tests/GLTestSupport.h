#pragma once
// One GLRenderer per backend for the whole test process: making a context and
// warming its programs costs about a second on llvmpipe.
#include "GLRenderer.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>

namespace phongd::test {

// The renderers are destroyed when the tests end, not by a static destructor:
// by then Mesa's own exit handlers have run, and OSMesa would crash.
class GLRenderers : public testing::Environment {
public:
    static GLRenderer& get(Backend backend) {
        auto& slot = instances()[backend];
        if (!slot) {
            ContextOptions options;
            options.backend = backend;
            slot = std::make_unique<GLRenderer>(options, Limits{});
        }
        return *slot;
    }
    void TearDown() override { instances().clear(); }

private:
    static std::map<Backend, std::unique_ptr<GLRenderer>>& instances() {
        static std::map<Backend, std::unique_ptr<GLRenderer>> renderers;
        return renderers;
    }
};

inline GLRenderer& rendererFor(Backend backend) {
    static testing::Environment* const registered = testing::AddGlobalTestEnvironment(new GLRenderers);
    (void)registered;
    return GLRenderers::get(backend);
}

inline std::string backendName(const testing::TestParamInfo<Backend>& info) {
    return toString(info.param);
}

}  // namespace phongd::test
