// Fragment stage of every surface-rendering method (docs/design.md §2).

#ifdef SHADING_PHONG
in vec3 v_worldPosition;
in vec3 v_worldNormal;
#else
SHADED_QUALIFIER in vec3 v_frontColor;
SHADED_QUALIFIER in vec3 v_backColor;
#ifdef COLOR_TEXTURE
SHADED_QUALIFIER in vec3 v_frontSpecular;
SHADED_QUALIFIER in vec3 v_backSpecular;
#endif
#endif
#ifdef COLOR_TEXTURE
in vec2 v_texcoord;
uniform sampler2D u_colorTexture;  // linear RGB, sampled by the rules of api/Texture.h
#endif

out vec4 o_color;

void main() {
#ifdef SHADING_PHONG
    // Phong shading: the interpolated normal, renormalised, lit per fragment.
    vec3 V = towardViewer(v_worldPosition);
    vec3 N = safeNormalize(v_worldNormal, V);  // a zero normal faces the viewer
    if (TWO_SIDED_LIGHTING && !gl_FrontFacing) N = -N;
#ifdef COLOR_TEXTURE
    g_surfaceColor = u_color * texture(u_colorTexture, v_texcoord).rgb;  // Od
#endif
    vec3 I = illuminate(v_worldPosition, N, V);
#elif defined(COLOR_TEXTURE)
    // Lit per vertex for Od = 1 (A) and apart from Od (B): I = Od ⊙ A + B.
    bool back = TWO_SIDED_LIGHTING && !gl_FrontFacing;
    vec3 Od = u_color * texture(u_colorTexture, v_texcoord).rgb;
    vec3 I = Od * (back ? v_backColor : v_frontColor) + (back ? v_backSpecular : v_frontSpecular);
#else
    // Without two-sided lighting the back colour is never read, so the linker
    // drops it and the vertex stage lights each vertex once.
    vec3 I = (TWO_SIDED_LIGHTING && !gl_FrontFacing) ? v_backColor : v_frontColor;
#endif
    // Each channel clamped to [0, 1]; the encoding is applied at readback.
    o_color = vec4(clamp(I, 0.0, 1.0), 1.0);
}
