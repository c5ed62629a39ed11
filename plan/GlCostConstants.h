#pragma once
// The GL cost model's constants: nanoseconds of one render worker's wall time
// on llvmpipe per unit of counted work (GlWork, CostEstimate.h). The lines
// between the markers are written by bench/cost_fit.py from the frames
// build/bench/phongd_cost_fit_bench measures (docs/programs.md, "Cost and
// deadlines", has the command, the machine and the fit's residuals); the
// parts' and textures' constants beside them were fitted on OBJ file sets
// with bench/CostBench.cpp.

namespace phongd {

// cost_fit.py: begin
constexpr double kFrameNs = 28000;         // a frame's fixed part: clear, finish, state
constexpr double kPixelNs = 1.86;          // clear, resolve and readback of a pixel
constexpr double kDrawNs = 4760;           // an object drawn: its program, uniforms, draw call
constexpr double kFragmentNs = 0.953;      // a shaded, depth-tested pixel-layer, lights aside
constexpr double kFragmentLightNs = 7.36;  // one light evaluation in a Phong fragment
constexpr double kTriangleLightNs = 59.9;  // one light evaluation in a triangle's edge quads (Phong)
constexpr double kTriangleNs = 89.7;       // set-up and binning of a triangle
constexpr double kVertexNs = 21.3;         // the vertex shader's fixed part, per vertex run
constexpr double kVertexLightNs = 14.8;    // one light evaluation at a Gouraud or flat vertex
// cost_fit.py: end

// A mesh's parts and textures (bench/CostBench.cpp on OBJ file sets): a draw
// call and its uniforms per part after the first; a textured part's texture
// uploaded (the GL path uploads it for each part, each frame), per texel; a
// fragment that samples a texture, beyond an untextured one's.
constexpr double kPartNs = 2000.0;
constexpr double kTexelUploadNs = 1.0;
constexpr double kTexturedFragmentNs = 2.0;

}  // namespace phongd
