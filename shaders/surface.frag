// Fragment stage of every surface-rendering method (DESIGN.md §2).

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
    if (u_twoSided && !gl_FrontFacing) N = -N;
    vec3 I = illuminate(v_worldPosition, N, V);
#else
    vec3 I = gl_FrontFacing ? v_frontColor : v_backColor;
#endif
    // Each channel clamped to [0, 1]; the encoding is applied at readback.
    o_color = vec4(clamp(I, 0.0, 1.0), 1.0);
}
