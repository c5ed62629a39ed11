// Fragment stage of every surface-rendering method (docs/design.md §2).

#ifdef SHADING_PHONG
in vec3 v_worldPosition;
in vec3 v_worldNormal;
#else
SHADED_QUALIFIER in vec3 v_frontColor;
SHADED_QUALIFIER in vec3 v_backColor;
#endif

out vec4 o_color;

void main() {
#ifdef SHADING_PHONG
    // Phong shading: the interpolated normal, renormalised, lit per fragment.
    vec3 V = towardViewer(v_worldPosition);
    vec3 N = safeNormalize(v_worldNormal, V);  // a zero normal faces the viewer
    if (TWO_SIDED_LIGHTING && !gl_FrontFacing) N = -N;
    vec3 I = illuminate(v_worldPosition, N, V);
#else
    // Without two-sided lighting the back colour is never read, so the linker
    // drops it and the vertex stage lights each vertex once.
    vec3 I = (TWO_SIDED_LIGHTING && !gl_FrontFacing) ? v_backColor : v_frontColor;
#endif
    // Each channel clamped to [0, 1]; the encoding is applied at readback.
    o_color = vec4(clamp(I, 0.0, 1.0), 1.0);
}
