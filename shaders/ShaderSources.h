#pragma once
// The GLSL sources of shaders/, embedded at build time (cmake/EmbedShaders.cmake).
#include <string_view>

namespace phongd::shaders {
extern const std::string_view lighting_glsl;  // docs/design.md §1, once, for every method
extern const std::string_view surface_vert;
extern const std::string_view surface_frag;
}  // namespace phongd::shaders
