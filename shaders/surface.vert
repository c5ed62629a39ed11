// Vertex stage of every surface-rendering method (docs/design.md §2).
// Injected: one of SHADING_FLAT, SHADING_GOURAUD, SHADING_PHONG; COLOR_TEXTURE
// where Od is u_color × a texel.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
#ifdef SHADING_FLAT
// Flat meshes repeat each triangle's centroid on its three vertices, so the
// face is lit once, at its centre, with its face normal.
layout(location = 2) in vec3 a_faceCenter;
#endif

#ifdef COLOR_TEXTURE
layout(location = 3) in vec2 a_texcoord;
out vec2 v_texcoord;
#endif

uniform mat4 u_worldFromObject;
uniform mat3 u_worldNormalFromObject;  // inverse transpose of u_worldFromObject's 3×3
uniform mat4 u_clipFromWorld;

#ifdef SHADING_PHONG
out vec3 v_worldPosition;
out vec3 v_worldNormal;
#else
// Front- and back-side intensities; the fragment stage picks by facing, which
// is how two-sided lighting works when lighting is done per vertex.
SHADED_QUALIFIER out vec3 v_frontColor;
SHADED_QUALIFIER out vec3 v_backColor;
#ifdef COLOR_TEXTURE
// I is linear in Od: I = Od ⊙ A + B, B the specular terms. The colours above
// carry A, these B; the fragment stage applies its texel's Od.
SHADED_QUALIFIER out vec3 v_frontSpecular;
SHADED_QUALIFIER out vec3 v_backSpecular;
#endif
#endif

void main() {
    vec4 worldPosition = u_worldFromObject * vec4(a_position, 1.0);
    gl_Position = u_clipFromWorld * worldPosition;
    vec3 worldNormal = u_worldNormalFromObject * a_normal;

#ifdef SHADING_PHONG
    v_worldPosition = worldPosition.xyz;
    v_worldNormal = worldNormal;
#else
#ifdef SHADING_FLAT
    vec3 P = (u_worldFromObject * vec4(a_faceCenter, 1.0)).xyz;
#else
    vec3 P = worldPosition.xyz;
#endif
    vec3 V = towardViewer(P);
    vec3 N = safeNormalize(worldNormal, V);  // a zero normal faces the viewer
#ifdef COLOR_TEXTURE
    // B is I at Od = 0; A + B is I at Od = 1.
    g_surfaceColor = vec3(0.0);
    v_frontSpecular = illuminate(P, N, V);
    v_backSpecular = TWO_SIDED_LIGHTING ? illuminate(P, -N, V) : v_frontSpecular;
    g_surfaceColor = vec3(1.0);
    v_frontColor = illuminate(P, N, V) - v_frontSpecular;
    v_backColor = TWO_SIDED_LIGHTING ? illuminate(P, -N, V) - v_backSpecular : v_frontColor;
#else
    v_frontColor = illuminate(P, N, V);
    v_backColor = TWO_SIDED_LIGHTING ? illuminate(P, -N, V) : v_frontColor;
#endif
#endif
#ifdef COLOR_TEXTURE
    v_texcoord = a_texcoord;
#endif
}
