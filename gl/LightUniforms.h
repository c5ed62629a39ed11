#pragma once
// Whether the driver holds --max-lights lights in a program. The general
// program sizes its light arrays by the limit (lighting.glsl: five arrays of
// LIGHT_SLOTS), and lights in the vertex shader (Gouraud) as in the fragment
// shader, so each stage's default uniform block must hold them. GL 3.3 asks
// only 1024 components a stage; a driver at that minimum holds 38 lights.

namespace phongd {

class GLFunctions;

// Uniform components the light arrays take per light: four vec3 arrays and a
// vec4 one, each element counted as a whole vec4 (what drivers allocate).
inline constexpr int kUniformComponentsPerLight = 5 * 4;
// What the rest of the program's uniforms take, rounded up from lighting.glsl
// and surface.vert / surface.frag (matrices, material, flags): a margin.
inline constexpr int kOtherUniformComponents = 256;

// The most lights a stage of `components` uniform components holds.
int lightsWithinUniformComponents(int components);

// Throws ContextError, naming --max-lights and the driver's bound, where
// either stage of the context cannot hold maxLights lights.
void checkLightUniforms(const GLFunctions& gl, int maxLights);

}  // namespace phongd
