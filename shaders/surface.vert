// Vertex stage of every surface-rendering method (docs/design.md §2).
// Injected: one of SHADING_FLAT, SHADING_GOURAUD, SHADING_PHONG.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
#ifdef SHADING_FLAT
// Flat meshes repeat each triangle's centroid on its three vertices, so the
// face is lit once, at its centre, with its face normal.
layout(location = 2) in vec3 a_faceCenter;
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
    v_frontColor = illuminate(P, N, V);
    v_backColor = TWO_SIDED_LIGHTING ? illuminate(P, -N, V) : v_frontColor;
#endif
}
