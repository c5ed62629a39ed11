#include "LightUniforms.h"

#include "GLFunctions.h"
#include "context/GLContext.h"

#include <algorithm>
#include <string>

namespace phongd {

int lightsWithinUniformComponents(int components) {
    return std::max(0, (components - kOtherUniformComponents) / kUniformComponentsPerLight);
}

void checkLightUniforms(const GLFunctions& gl, int maxLights) {
    GLint vertex = 0, fragment = 0;
    gl.GetIntegerv(GL_MAX_VERTEX_UNIFORM_COMPONENTS, &vertex);
    gl.GetIntegerv(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, &fragment);
    const int components = std::min(vertex, fragment);
    const int most = lightsWithinUniformComponents(components);
    if (maxLights > most) {
        throw ContextError("--max-lights " + std::to_string(maxLights) + " is more than this driver's programs hold: " +
                           std::to_string(components) + " uniform components a shader stage hold at most " +
                           std::to_string(most) + " lights");
    }
}

}  // namespace phongd
