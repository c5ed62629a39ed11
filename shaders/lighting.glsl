// The illumination equation of docs/design.md §1, once. Flat and Gouraud shading
// call illuminate() in the vertex stage, Phong shading in the fragment stage.
//
// A program is specialised to its scene (SurfaceProgram.cpp injects these):
//   POINT_LIGHTS, DIRECTIONAL_LIGHTS, SPOT_LIGHTS, AREA_LIGHTS
//                     how many lights of each type; the light arrays hold the
//                     point lights first, then directional, spot, area
//   LIGHT_SLOTS       size of the light arrays (at least 1)
//   SPECULAR_TERM     1 where the object's ks·Os can be non-zero, else 0
//   TWO_SIDED         1 where a back face can be seen and is lit with −N
//   ORTHOGRAPHIC      1 for an orthographic camera (V constant)
//   ATTENUATED        1 where some light has f_rad ≠ 1 (attenuation other than [1, 0, 0])
// and, in either kind of program:
//   COLOR_TEXTURE     Od is u_color × a texel: illuminate() reads Od from
//                     g_surfaceColor, which the stage that lights sets first
// or it is the general program, for any scene, with those as uniforms:
//   GENERAL_PROGRAM
// and always:
//   MAX_AREA_SAMPLES  size of the area lights' sample block
//   SPECULAR_BLINN    S = max(N·H, 0)^n instead of max(R·V, 0)^n
//
// Why specialise: llvmpipe runs a fragment shader as masked SIMD, so a branch
// on a light's type costs every branch for every light, and a loop over a
// uniform count cannot be unrolled. With the counts as constants, each light
// is straight-line code of its own type, and absent terms are not compiled.

#ifdef GENERAL_PROGRAM
uniform ivec4 u_lightEnd;  // where the point, directional, spot and area ranges end
uniform bool u_twoSided;
uniform bool u_orthographic;
#define POINT_END u_lightEnd.x
#define DIRECTIONAL_END u_lightEnd.y
#define SPOT_END u_lightEnd.z
#define AREA_END u_lightEnd.w
#define TWO_SIDED_LIGHTING u_twoSided
#define ORTHOGRAPHIC_VIEW u_orthographic
#define HAS_POINT_LIGHTS 1
#define HAS_DIRECTIONAL_LIGHTS 1
#define HAS_SPOT_LIGHTS 1
#define HAS_AREA_LIGHTS 1
#define HAS_SPECULAR_TERM 1
#define RADIAL_ATTENUATION true
#else
#define POINT_END POINT_LIGHTS
#define DIRECTIONAL_END (POINT_END + DIRECTIONAL_LIGHTS)
#define SPOT_END (DIRECTIONAL_END + SPOT_LIGHTS)
#define AREA_END (SPOT_END + AREA_LIGHTS)
#define TWO_SIDED_LIGHTING (TWO_SIDED != 0)
#define ORTHOGRAPHIC_VIEW (ORTHOGRAPHIC != 0)
// A loop of no iterations still costs llvmpipe its setup: types absent are not compiled.
#define HAS_POINT_LIGHTS (POINT_LIGHTS > 0)
#define HAS_DIRECTIONAL_LIGHTS (DIRECTIONAL_LIGHTS > 0)
#define HAS_SPOT_LIGHTS (SPOT_LIGHTS > 0)
#define HAS_AREA_LIGHTS (AREA_LIGHTS > 0)
#define HAS_SPECULAR_TERM SPECULAR_TERM
#define RADIAL_ATTENUATION (ATTENUATED != 0)
#endif

// Point, spot: the light's world position. Directional: L itself (unit, toward the light).
uniform vec3 u_lightPosition[LIGHT_SLOTS];
// Spot: the cone's axis (unit, away from the light). Area: the emitter normal n_e.
uniform vec3 u_lightDirection[LIGHT_SLOTS];
// Il; for an area light, Il / M, each sample's share.
uniform vec3 u_lightIntensity[LIGHT_SLOTS];
uniform vec3 u_lightAttenuation[LIGHT_SLOTS];  // a0, a1, a2 of f_rad
// Spot: (cos cutoff, Warn exponent e, –, –). Area: (–, –, first sample, sample count).
uniform vec4 u_lightParameters[LIGHT_SLOTS];

#if HAS_AREA_LIGHTS
// Every area light's sample points, world positions in xyz.
layout(std140) uniform AreaSamples {
    vec4 u_areaSample[MAX_AREA_SAMPLES];
};
#endif

uniform vec3 u_ambient;         // Ia
uniform vec3 u_eyePosition;     // the camera, for perspective
uniform vec3 u_towardViewer;    // −(view direction): V for orthographic

uniform vec3 u_color;           // Od
uniform vec3 u_specularColor;   // Os
uniform float u_ka;
uniform float u_kd;
uniform float u_ks;
uniform float u_shininess;      // n

#ifdef COLOR_TEXTURE
vec3 g_surfaceColor = vec3(1.0);  // Od at the point being lit
#define SURFACE_COLOR g_surfaceColor
#else
#define SURFACE_COLOR u_color
#endif

// A unit vector, or fallback where v is zero (a degenerate normal, a light or
// camera exactly on the surface): never the NaN that normalize(0) gives.
vec3 safeNormalize(vec3 v, vec3 fallback) {
    float lengthSquared = dot(v, v);
    return lengthSquared > 1e-30 ? v * inversesqrt(lengthSquared) : fallback;
}

// x^n for x ≥ 0, with x^0 = 1 for every x, 0^0 included. GLSL's pow(0, n) is
// undefined, so zero is answered here.
float specularPower(float x, float n) {
    // A select, not a branch: pow(x, 0) is 1 for x > 0 already, so only x = 0
    // needs n looked at.
    return x > 0.0 ? pow(x, n) : (n == 0.0 ? 1.0 : 0.0);
}

// V: from the surface point toward the viewer.
vec3 towardViewer(vec3 P) {
    return ORTHOGRAPHIC_VIEW ? u_towardViewer : safeNormalize(u_eyePosition - P, u_towardViewer);
}

// f_rad(d) = min(1, 1 / (a0 + a1·d + a2·d²)); the coefficients are ≥ 0, so a
// denominator ≤ 1 (zero included) gives 1 without a division.
float radialAttenuation(vec3 a, float d) {
    float denominator = a.x + a.y * d + a.z * d * d;
    return denominator > 1.0 ? 1.0 / denominator : 1.0;
}

// L and f_rad(d) of a light at `position` seen from P: one inverse square
// root gives both the direction and the distance. A light exactly on the
// surface counts as straight above it (L = N, d = 0).
vec3 towardLight(vec3 position, vec3 P, vec3 N, vec3 attenuation, out float fRad) {
    vec3 toLight = position - P;
    float distanceSquared = dot(toLight, toLight);
    if (!(distanceSquared > 1e-30)) {
        fRad = RADIAL_ATTENUATION ? radialAttenuation(attenuation, 0.0) : 1.0;
        return N;
    }
    float inverseDistance = inversesqrt(distanceSquared);
    fRad = RADIAL_ATTENUATION ? radialAttenuation(attenuation, distanceSquared * inverseDistance) : 1.0;
    return toLight * inverseDistance;
}

// kd·Od·max(N·L, 0) + ks·Os·S: what one unit of light from direction L gives.
vec3 reflected(vec3 N, vec3 V, vec3 L) {
    float NdotL = dot(N, L);
    // N·L ≤ 0: max(N·L, 0) = 0 and S = 0, no highlight through the back.
    vec3 result = vec3(0.0);
    if (NdotL > 0.0) {
        // Diffuse (Lambert): kd · Od · N·L.
        result = u_kd * SURFACE_COLOR * NdotL;
#if HAS_SPECULAR_TERM
#ifdef SPECULAR_BLINN
        // Blinn: S = max(N·H, 0)^n, H = normalize(L + V); a zero L + V gives N·H = 0.
        vec3 H = safeNormalize(L + V, vec3(0.0));
        float S = specularPower(max(dot(N, H), 0.0), u_shininess);
#else
        // Phong: S = max(R·V, 0)^n, R = 2(N·L)N − L.
        vec3 R = 2.0 * NdotL * N - L;
        float S = specularPower(max(dot(R, V), 0.0), u_shininess);
#endif
        result += u_ks * u_specularColor * S;
#endif
    }
    return result;
}

// I at world point P with unit normal N, seen along unit V.
vec3 illuminate(vec3 P, vec3 N, vec3 V) {
    // Ambient: ka · Ia · Od.
    vec3 I = u_ka * u_ambient * SURFACE_COLOR;

#if HAS_POINT_LIGHTS
    // Point lights: f_rad · Il · [kd·Od·max(N·L, 0) + ks·Os·S], f_ang = 1.
    for (int i = 0; i < POINT_END; ++i) {
        float fRad;
        vec3 L = towardLight(u_lightPosition[i], P, N, u_lightAttenuation[i], fRad);
        I += fRad * u_lightIntensity[i] * reflected(N, V, L);
    }
#endif

#if HAS_DIRECTIONAL_LIGHTS
    // Directional lights: f_rad = f_ang = 1.
    for (int i = POINT_END; i < DIRECTIONAL_END; ++i) {
        I += u_lightIntensity[i] * reflected(N, V, u_lightPosition[i]);
    }
#endif

#if HAS_SPOT_LIGHTS
    // Spot lights: a point light times Warn's f_ang = 0 outside the cone,
    // (cos α)^e inside; α is the angle between the axis and the ray from the light to P.
    for (int i = DIRECTIONAL_END; i < SPOT_END; ++i) {
        float fRad;
        vec3 L = towardLight(u_lightPosition[i], P, N, u_lightAttenuation[i], fRad);
        float cosAlpha = dot(-L, u_lightDirection[i]);
        if (cosAlpha < u_lightParameters[i].x) continue;
        float fAng = specularPower(cosAlpha, u_lightParameters[i].y);
        I += fRad * fAng * u_lightIntensity[i] * reflected(N, V, L);
    }
#endif

#if HAS_AREA_LIGHTS
    // Area lights: M points of intensity Il/M each, attenuated and weighted by
    // the emitter's cosine max(0, n_e·(−L)).
    for (int i = SPOT_END; i < AREA_END; ++i) {
        vec3 emitterNormal = u_lightDirection[i];
        int first = int(u_lightParameters[i].z);
        int count = int(u_lightParameters[i].w);
        vec3 sum = vec3(0.0);
        for (int s = first; s < first + count; ++s) {
            float fRad;
            vec3 L = towardLight(u_areaSample[s].xyz, P, N, u_lightAttenuation[i], fRad);
            float emitterCosine = max(dot(emitterNormal, -L), 0.0);
            if (emitterCosine <= 0.0) continue;
            sum += emitterCosine * fRad * reflected(N, V, L);
        }
        I += u_lightIntensity[i] * sum;
    }
#endif
    return I;
}
