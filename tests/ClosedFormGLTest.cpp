// Scenes whose pixels are computed by hand from docs/design.md §1, rendered on
// every backend and every method the scene allows, and by the reference ray
// caster: an independent check of both (GL/… needs a context, Reference/… not).
#include "DecodedImage.h"
#include "GLTestSupport.h"
#include "ImageEncoder.h"
#include "RenderError.h"
#include "TestSupport.h"
#include "ReferenceRenderer.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace phongd {
namespace {

using test::rendererFor;
using test::sceneFrom;

// Per channel, for every pick, on float output (a GL_RGBA32F readback, or the
// reference's doubles stored as float):
// - GL: the shaders compute in 32-bit float. Each input is rounded to float
//   (6e-8 relative), and llvmpipe's normalize, pow and the interpolation of
//   positions and normals add a few ulps each; every scene here passes at
//   1e-6 on llvmpipe. 1e-5 leaves room for another driver's fused multiply-adds and pow,
//   and is still 1/400 of an 8-bit step: a coefficient, a term or a falloff
//   off by 0.1 % fails.
// - Reference: double precision throughout, then stored as float: the float
//   rounding (6e-8 of a value ≤ 1) is what is left. 1e-9 would be the double
//   arithmetic itself; the image is float, so the reference is held to the
//   float rounding of its value, 1e-7, and asked for 1e-9 where a test reads its
//   doubles directly.
constexpr double kGlTolerance = 1e-5;
constexpr double kReferenceTolerance = 1e-7;

struct Rgb {
    double r, g, b;
};

void expectPixel(const Image& image, int x, int row, Rgb expected, const std::string& what, double tolerance) {
    EXPECT_NEAR(image.at(x, row, 0), expected.r, tolerance) << what << " red at (" << x << ", " << row << ")";
    EXPECT_NEAR(image.at(x, row, 1), expected.g, tolerance) << what << " green at (" << x << ", " << row << ")";
    EXPECT_NEAR(image.at(x, row, 2), expected.b, tolerance) << what << " blue at (" << x << ", " << row << ")";
}

bool isBackground(const Image& image, int x, int row) {
    return image.at(x, row, 0) == 0.0f && image.at(x, row, 1) == 0.0f && image.at(x, row, 2) == 0.0f;
}

const char* const kMethods[] = {"flat", "gouraud", "phong"};

// The parameter names a GL backend ("egl", "osmesa") or "reference".
class ClosedFormTest : public testing::TestWithParam<std::string> {
protected:
    Image render(const std::string& json) {
        Scene scene = sceneFrom(json);
        if (GetParam() == "reference") {
            // The reference has one method, the exact one: every method's
            // closed form must come out of it too.
            scene.render.shading = ShadingMethod::Reference;
            return renderReference(scene).image;
        }
        return rendererFor(*parseBackend(GetParam())).render(scene, Readback::Float);
    }
    bool isReference() const { return GetParam() == "reference"; }
    double tolerance() const { return isReference() ? kReferenceTolerance : kGlTolerance; }
    void expectPixel(const Image& image, int x, int row, Rgb expected, const std::string& what) const {
        phongd::expectPixel(image, x, row, expected, what, tolerance());
    }
};

// GL-only behaviour: readback paths, multisampling, the renderer's limits.
class ClosedFormGLTest : public testing::TestWithParam<Backend> {
protected:
    // A renderer of its own, on this test's backend, with a low triangle limit.
    std::unique_ptr<GLRenderer> rendererWithTriangleLimit(long long maxTriangles) {
        Limits limits;
        limits.maxTriangles = maxTriangles;
        ContextOptions options;
        options.backend = GetParam();
        return std::make_unique<GLRenderer>(options, limits);
    }
};

// I = ka · Ia · Od on every pixel the sphere covers, whatever the method.
TEST_P(ClosedFormTest, AmbientOnlyIsExactEverywhereOnTheObject) {
    const double ka = 0.4;
    const Rgb Ia{1.0, 1.0, 0.8}, Od{1.0, 0.5, 0.25};
    const Rgb expected{ka * Ia.r * Od.r, ka * Ia.g * Od.g, ka * Ia.b * Od.b};
    for (const char* method : kMethods) {
        const Image image = render(std::string(R"({"image": {"width": 64, "height": 64},
            "ambient": [1, 1, 0.8], "lights": [],
            "objects": [{"type": "sphere", "material": {"color": [1, 0.5, 0.25], "ka": 0.4}}],
            "render": {"shading": ")") + method + R"("}})");
        int covered = 0;
        for (int row = 0; row < 64; ++row) {
            for (int x = 0; x < 64; ++x) {
                if (isBackground(image, x, row)) continue;
                ++covered;
                expectPixel(image, x, row, expected, method);
            }
        }
        // The silhouette of a unit sphere seen from 3 units away subtends
        // asin(1/3): a disk of radius tan(asin(1/3)) / tan(22.5°) · 32 pixels.
        const double radius = (1.0 / std::sqrt(8.0)) / std::tan(glm::radians(22.5)) * 32.0;
        EXPECT_NEAR(covered, glm::pi<double>() * radius * radius, 0.03 * glm::pi<double>() * radius * radius) << method;
    }
}

// An orthographic view of a plane facing the camera under a directional light
// at θ = 60° from the normal: N·L = cos θ everywhere, V = N, so
//   Phong: R·V = cos θ           → S = cos^n θ
//   Blinn: N·H = cos(θ/2)        → S = cos^n(θ/2)
std::string tiltedLightPlane(const char* method, const char* specular, double shininess) {
    std::ostringstream json;
    json.precision(17);  // the light's direction to double precision: 6 digits would move N·L by 1e-7
    json << R"({"image": {"width": 32, "height": 32},
        "camera": {"projection": "orthographic", "position": [0, 0, 5], "height": 2},
        "ambient": 0.5,
        "lights": [{"type": "directional", "direction": [)" << -std::sin(glm::radians(60.0)) << ", 0, "
         << -std::cos(glm::radians(60.0)) << R"(], "intensity": [1, 0.8, 0.6]}],
        "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 4,
                     "material": {"color": 1, "ka": 0.2, "kd": 0.5, "ks": 0.3, "shininess": )"
         << shininess << R"(}}],
        "render": {"shading": ")" << method << R"(", "specular": ")" << specular << R"(", "tessellation": 2}})";
    return json.str();
}

TEST_P(ClosedFormTest, DirectionalLightOnAPlaneFollowsTheFormulas) {
    const double theta = glm::radians(60.0), n = 2.0, ka = 0.2, Ia = 0.5, kd = 0.5, ks = 0.3;
    const double Il[3] = {1.0, 0.8, 0.6};
    const double phongS = std::pow(std::cos(theta), n);        // 0.25
    const double blinnS = std::pow(std::cos(theta / 2.0), n);  // 0.75
    for (const char* method : kMethods) {
        const Image phong = render(tiltedLightPlane(method, "phong", n));
        const Image blinn = render(tiltedLightPlane(method, "blinn", n));
        auto expected = [&](double S) {
            auto channel = [&](int c) { return ka * Ia + Il[c] * (kd * std::cos(theta) + ks * S); };
            return Rgb{channel(0), channel(1), channel(2)};
        };
        for (auto [x, row] : {std::pair{0, 0}, {16, 16}, {31, 31}, {5, 27}}) {
            expectPixel(phong, x, row, expected(phongS), std::string(method) + "/phong");
            expectPixel(blinn, x, row, expected(blinnS), std::string(method) + "/blinn");
            // The two highlights differ by exactly ks · Il · (cos^n(θ/2) − cos^n θ).
            EXPECT_NEAR(blinn.at(x, row, 0) - phong.at(x, row, 0), ks * Il[0] * (blinnS - phongS), 2.0 * tolerance());
        }
    }
}

// Point light straight above the plane's centre at height h: at distance d,
// N·L = h/d and f_rad = min(1, 1 / (a0 + a1·d + a2·d²)).
TEST_P(ClosedFormTest, PointLightAttenuatesWithDistance) {
    const double h = 1.0;
    const Attenuation cases[] = {{0.0, 0.0, 1.0}, {1.0, 1.0, 0.0}, {0.25, 0.0, 0.0}, {1.0, 0.0, 0.0}};
    for (const Attenuation& a : cases) {
        std::ostringstream json;
        json << R"({"image": {"width": 64, "height": 64},
            "camera": {"projection": "orthographic", "position": [0, 0, 5], "height": 4},
            "lights": [{"type": "point", "position": [0, 0, )" << h << R"(], "intensity": 1,
                        "attenuation": [)" << a.constant << ", " << a.linear << ", " << a.quadratic << R"(]}],
            "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 8,
                         "material": {"ka": 0, "kd": 1, "ks": 0}}],
            "render": {"shading": "phong"}})";
        const Image image = render(json.str());
        for (auto [x, row] : {std::pair{32, 32}, {40, 32}, {0, 0}, {63, 10}, {20, 50}}) {
            // The pixel centre in world units: 64 pixels span [-2, 2].
            const double wx = (x + 0.5) / 64.0 * 4.0 - 2.0;
            const double wy = 2.0 - (row + 0.5) / 64.0 * 4.0;
            const double d = std::sqrt(wx * wx + wy * wy + h * h);
            const double fRad = std::min(1.0, 1.0 / (a.constant + a.linear * d + a.quadratic * d * d));
            const double I = fRad * (h / d);
            std::ostringstream what;
            what << "attenuation [" << a.constant << ", " << a.linear << ", " << a.quadratic << "]";
            expectPixel(image, x, row, {I, I, I}, what.str());
        }
    }
}

// f_rad = min(1, 1/denominator) where the denominator falls below 1: near the
// light the clamp holds f_rad at 1, farther out 1/denominator takes over. A
// light with a1 = a2 = 0 and a0 < 1 alone is drawn by a program that knows
// f_rad = 1 and never evaluates it; beside an attenuated light it goes
// through the same f_rad(d) as the other. Each scene is drawn by the
// specialised program and, on GL, by the general one too.
TEST_P(ClosedFormTest, AttenuationIsClampedWhereTheDenominatorIsBelowOne) {
    struct PointAt {
        double x, intensity;
        Attenuation a;
    };
    const std::vector<std::vector<PointAt>> cases = {
        {{0.0, 1.0, {0.0, 0.0, 0.5}}},                                  // 0.5 under the light, 4.5 at the corners
        {{0.0, 0.8, {0.1, 0.3, 0.0}}},                                  // 0.4 under it, 1 at the corners
        {{0.0, 0.4, {0.25, 0.0, 0.0}}, {1.0, 0.5, {0.0, 0.0, 0.5}}},  // a0 = 0.25 beside an attenuated light
    };
    const double h = 1.0;
    for (const std::vector<PointAt>& lights : cases) {
        std::ostringstream json, what;
        json << R"({"image": {"width": 64, "height": 64},
            "camera": {"projection": "orthographic", "position": [0, 0, 5], "height": 4}, "lights": [)";
        for (const PointAt& light : lights) {
            json << (&light == &lights[0] ? "" : ", ") << R"({"type": "point", "position": [)" << light.x << ", 0, "
                 << h << R"(], "intensity": )" << light.intensity << R"(, "attenuation": [)" << light.a.constant << ", "
                 << light.a.linear << ", " << light.a.quadratic << "]}";
            what << "[" << light.a.constant << ", " << light.a.linear << ", " << light.a.quadratic << "] ";
        }
        json << R"(], "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 8,
                         "material": {"ka": 0, "kd": 1, "ks": 0}}], "render": {"shading": "phong"}})";
        std::vector<std::pair<std::string, Image>> images{{"specialised", render(json.str())}};
        if (!isReference()) {
            GLRenderer& general = test::generalRendererFor(*parseBackend(GetParam()));
            images.emplace_back("general", general.render(sceneFrom(json.str()), Readback::Float));
        }
        for (const auto& [program, image] : images) {
            int clamped = 0;
            for (auto [x, row] : {std::pair{32, 32}, {36, 30}, {47, 33}, {0, 0}, {63, 10}, {20, 50}}) {
                // The pixel centre in world units: 64 pixels span [-2, 2].
                const double wx = (x + 0.5) / 64.0 * 4.0 - 2.0;
                const double wy = 2.0 - (row + 0.5) / 64.0 * 4.0;
                double I = 0.0;
                for (const PointAt& light : lights) {
                    const double d = std::sqrt((wx - light.x) * (wx - light.x) + wy * wy + h * h);
                    const double denominator = light.a.constant + light.a.linear * d + light.a.quadratic * d * d;
                    clamped += denominator < 1.0;
                    I += std::min(1.0, 1.0 / denominator) * light.intensity * (h / d);
                }
                expectPixel(image, x, row, {I, I, I}, what.str() + program);
            }
            EXPECT_GT(clamped, 1) << "the picks must reach where the clamp holds";
        }
    }
}

// Warn's f_ang = (cos α)^e for a fractional e: 2.5 is neither 2 nor 3. A plane
// under a spot straight above it at height h, diffuse only: inside the cone
// I = ka + (h/d)^e · kd · (h/d), cos α = N·L = h/d.
TEST_P(ClosedFormTest, SpotExponentMayBeFractional) {
    const double h = 2.0, e = 2.5, ka = 0.1, kd = 0.8;
    const Image image = render(R"({"image": {"width": 33, "height": 33},
        "camera": {"projection": "orthographic", "position": [0, 5, 0], "up": [0, 0, -1], "height": 4},
        "ambient": 1,
        "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cutoff": 40, "exponent": 2.5}],
        "objects": [{"type": "plane", "size": 6, "material": {"ka": 0.1, "kd": 0.8, "ks": 0}}],
        "render": {"shading": "phong"}})");
    const double radius = h * std::tan(glm::radians(40.0)), pixel = 4.0 / 33.0;
    int inside = 0;
    for (int row = 0; row < 33; ++row) {
        for (int x = 0; x < 33; ++x) {
            const double wx = (x + 0.5) * pixel - 2.0, wz = (row + 0.5) * pixel - 2.0;
            const double r = std::sqrt(wx * wx + wz * wz);
            if (r > radius - pixel) continue;  // the cone's edge is SpotConeEndsAtHTanCutoff's
            const double cosAlpha = h / std::sqrt(r * r + h * h);
            const double I = ka + std::pow(cosAlpha, e) * kd * cosAlpha;
            ++inside;
            ASSERT_NEAR(image.at(x, row, 0), I, tolerance()) << "pixel (" << x << ", " << row << "), r = " << r;
        }
    }
    EXPECT_GT(inside, 300);  // π · ((1.678 − 0.121) / 0.121)² ≈ 520 pixels
}

// The light at the eye, looking at the sphere's centre: N = L = V = R = H, so
// the centre pixel is ka·Ia + kd + ks exactly. 65 pixels: one centre lies on
// the axis, and level 32 puts a vertex exactly there for Gouraud.
TEST_P(ClosedFormTest, SphereCentreWithTheLightAtTheEye) {
    const double ka = 0.1, kd = 0.5, ks = 0.25;
    for (const char* method : {"gouraud", "phong"}) {
        for (const char* specular : {"phong", "blinn"}) {
            const Image image = render(std::string(R"({"image": {"width": 65, "height": 65},
                "lights": [{"type": "point", "position": [0, 0, 3]}],
                "objects": [{"type": "sphere", "material": {"ka": 0.1, "kd": 0.5, "ks": 0.25}}],
                "render": {"tessellation": 32, "shading": ")") + method + R"(", "specular": ")" + specular + R"("}})");
            const double I = ka * 1.0 + kd + ks;
            expectPixel(image, 32, 32, {I, I, I}, std::string(method) + "/" + specular);
        }
    }
}

// Seen from behind, two-sided lighting flips N toward the viewer; without it
// the back is lit only by the ambient term.
TEST_P(ClosedFormTest, TwoSidedLightingLightsTheBack) {
    for (const char* method : kMethods) {
        for (bool twoSided : {true, false}) {
            const Image image = render(std::string(R"({"image": {"width": 16, "height": 16},
                "camera": {"projection": "orthographic", "position": [0, 0, -5], "height": 2},
                "lights": [{"type": "directional", "direction": [0, 0, 1]}],
                "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 4,
                             "material": {"ka": 0.2, "kd": 0.6, "ks": 0}}],
                "render": {"shading": ")") + method + R"(", "two_sided": )" + (twoSided ? "true" : "false") + "}}");
            const double I = twoSided ? 0.2 + 0.6 : 0.2;
            expectPixel(image, 8, 8, {I, I, I}, std::string(method) + (twoSided ? " two-sided" : " one-sided"));
        }
    }
}

// Stability: x^0 = 1 for every x ≥ 0, including 0^0. The view is tilted so
// that R·V < 0 while N·L > 0: max(R·V, 0) = 0, and 0^0 must give S = 1.
TEST_P(ClosedFormTest, ZeroToTheZeroIsOne) {
    for (double n : {0.0, 2.0}) {
        std::ostringstream json;
        json << R"({"image": {"width": 16, "height": 16},
            "camera": {"projection": "orthographic", "position": [0, -5, 5], "height": 1},
            "ambient": 1,
            "lights": [{"type": "directional", "direction": [0, 0.8, -0.6]}],
            "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 4,
                         "material": {"ka": 0.1, "kd": 0.5, "ks": 0.3, "shininess": )" << n << R"(}}]})";
        const Image image = render(json.str());
        // L = (0, −0.8, 0.6): N·L = 0.6; R = (0, 0.8, 0.6); V = (0, −1, 1)/√2: R·V < 0.
        const double S = n == 0.0 ? 1.0 : 0.0;
        const double I = 0.1 + 0.5 * 0.6 + 0.3 * S;
        expectPixel(image, 8, 8, {I, I, I}, "shininess " + std::to_string(n));
    }
}

// Stability: a light exactly in the surface's plane, and on it, gives no NaN.
// Away from it the light grazes (N·L = 0) and only the ambient term is left;
// where the light sits exactly on a lit point, docs/design.md §1's convention
// (L = N, as if straight above) applies: Gouraud's level-2 plane has a vertex
// there, lit with ka + kd + ks = 1.3, clamped to 1.
TEST_P(ClosedFormTest, LightOnTheSurfaceGivesNoNaN) {
    for (const char* method : kMethods) {
        const Image image = render(std::string(R"({"image": {"width": 33, "height": 33},
            "camera": {"projection": "orthographic", "position": [0, 0, 5], "height": 2},
            "lights": [{"type": "point", "position": [0, 0, 0]}],
            "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 4, "tessellation": 2,
                         "material": {"ka": 0.1, "kd": 0.7, "ks": 0.5}}],
            "render": {"shading": ")") + method + R"("}})");
        for (float value : image.floats) ASSERT_TRUE(std::isfinite(value)) << method;
        if (std::string(method) == "gouraud") {
            expectPixel(image, 16, 16, {1.0, 1.0, 1.0}, method);  // the vertex under the light
        } else {
            expectPixel(image, 2, 2, {0.1, 0.1, 0.1}, method);
            expectPixel(image, 30, 16, {0.1, 0.1, 0.1}, method);
        }
    }
}

// Stability: zero normals (a degenerate input) face the viewer instead of
// turning into NaN; flat shading uses the face's own normal anyway.
TEST_P(ClosedFormTest, ZeroNormalsFaceTheViewer) {
    const char* scene = R"({"image": {"width": 16, "height": 16},
        "camera": {"projection": "orthographic", "position": [0, 0, 5], "height": 2},
        "lights": [{"type": "directional", "direction": [0, -0.6, -0.8]}],
        "objects": [{"type": "mesh", "positions": [-2, -2, 0, 2, -2, 0, 0, 2, 0],
                     "normals": %NORMALS%, "material": {"ka": 0.1, "kd": 0.5, "ks": 0}}],
        "render": {"shading": "%METHOD%"}})";
    auto withNormals = [&](const std::string& normals, const std::string& method) {
        std::string json = scene;
        json.replace(json.find("%NORMALS%"), 9, normals);
        json.replace(json.find("%METHOD%"), 8, method);
        return json;
    };
    for (const char* method : kMethods) {
        const Image image = render(withNormals("[0, 0, 0, 0, 0, 0, 0, 0, 0]", method));
        for (float value : image.floats) ASSERT_TRUE(std::isfinite(value)) << method;
        // N = V = (0, 0, 1), L = (0, 0.6, 0.8): I = ka + kd · 0.8.
        expectPixel(image, 8, 10, {0.1 + 0.5 * 0.8, 0.1 + 0.5 * 0.8, 0.1 + 0.5 * 0.8}, method);
    }
}

// A spot light straight down onto a plane from height h: the cone meets the
// plane in a circle of radius h·tan(cutoff). Inside, I = ka·Ia + f_ang·kd·N·L
// with f_ang = (cos α)^e; one pixel beyond the edge, only the ambient term.
TEST_P(ClosedFormTest, SpotConeEndsAtHTanCutoff) {
    const double h = 2.0, cutoff = 30.0, e = 3.0, ka = 0.1, kd = 0.8;
    const Image image = render(R"({"image": {"width": 101, "height": 101},
        "camera": {"projection": "orthographic", "position": [0, 5, 0], "up": [0, 0, -1], "height": 4},
        "ambient": 1,
        "lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0], "cutoff": 30, "exponent": 3}],
        "objects": [{"type": "plane", "size": 6, "material": {"ka": 0.1, "kd": 0.8, "ks": 0}}],
        "render": {"shading": "phong"}})");
    const double radius = h * std::tan(glm::radians(cutoff));  // 1.1547 world units
    const double pixel = 4.0 / 101.0;
    int inside = 0, outside = 0;
    for (int row = 0; row < 101; ++row) {
        for (int x = 0; x < 101; ++x) {
            const double wx = (x + 0.5) * pixel - 2.0, wz = (row + 0.5) * pixel - 2.0;
            const double r = std::sqrt(wx * wx + wz * wz);
            if (std::fabs(r - radius) < pixel) continue;  // the edge pixel itself may go either way
            const double d = std::sqrt(r * r + h * h), cosAlpha = h / d;  // cos α = N·L here
            const double I = r < radius ? ka + std::pow(cosAlpha, e) * kd * cosAlpha : ka;
            (r < radius ? inside : outside)++;
            ASSERT_NEAR(image.at(x, row, 0), I, tolerance()) << "pixel (" << x << ", " << row << "), r = " << r;
        }
    }
    EXPECT_GT(inside, 2400);  // π · ((1.1547 − 0.0396) / 0.0396)² ≈ 2490 pixels short of the edge ring
    EXPECT_GT(outside, 5000);
}

// A rectangular area light over a plane, diffuse only, inverse-square falloff
// with every distance ≥ 1. The reference integrates the light: it is held to
// Lambert's polygon formula (see AreaLightTest) within the tolerance its
// cubature is written to, 1e-4. The GL path sums M = 256 points, and is held
// at float precision to that sum worked here from docs/lights.md's own
// definition of them (s = (i + ½)/M, t the base-2 radical inverse of i plus
// half a stratum, the point center + (s − ½)·u + (t − ½)·v, each Il/M, times
// f_rad(d) and the emitter's cosine): a wrong pattern, a wrong emitter normal
// or a missing cosine moves it by far more than 1e-5.
double radicalInverse(unsigned i) {
    double result = 0.0;
    for (double digit = 0.5; i != 0; i >>= 1, digit /= 2.0) {
        if (i & 1u) result += digit;
    }
    return result;
}

TEST_P(ClosedFormTest, RectangularLightFollowsLambertsFormula) {
    const Image image = render(R"({"image": {"width": 64, "height": 64},
        "camera": {"projection": "orthographic", "position": [0, 5, 0], "up": [0, 0, -1], "height": 4},
        "ambient": 0,
        "lights": [{"type": "area", "shape": "rect", "center": [0, 1.5, 0], "u": [1.5, 0, 0], "v": [0, 0, 0.5],
                    "intensity": 1, "attenuation": [0, 0, 1], "samples": 256}],
        "objects": [{"type": "plane", "size": 6, "material": {"ka": 0, "kd": 1, "ks": 0}}],
        "render": {"shading": "phong"}})");
    const glm::dvec3 center(0, 1.5, 0), u(1.5, 0, 0), v(0, 0, 0.5), emitterNormal(0, -1, 0), N(0, 1, 0);
    const std::vector<glm::dvec3> corners = {{-0.75, 1.5, -0.25}, {0.75, 1.5, -0.25}, {0.75, 1.5, 0.25}, {-0.75, 1.5, 0.25}};
    constexpr int M = 256;  // a power of two: half a stratum is 0.5/M
    for (auto [x, row] : {std::pair{32, 32}, {40, 30}, {50, 10}, {5, 60}, {20, 45}}) {
        const glm::dvec3 P((x + 0.5) / 16.0 - 2.0, 0.0, (row + 0.5) / 16.0 - 2.0);
        if (isReference()) {
            double sum = 0.0;
            for (std::size_t i = 0; i < 4; ++i) {
                const glm::dvec3 a = glm::normalize(corners[i] - P), b = glm::normalize(corners[(i + 1) % 4] - P);
                sum += std::acos(glm::dot(a, b)) * glm::normalize(glm::cross(a, b)).y;
            }
            const double I = 0.5 * std::fabs(sum) / 0.75;  // area 1.5 × 0.5
            phongd::expectPixel(image, x, row, {I, I, I}, "rectangle light, integrated", 1e-4);
            continue;
        }
        double I = 0.0;
        for (int i = 0; i < M; ++i) {
            const double s = (i + 0.5) / M, t = radicalInverse(unsigned(i)) + 0.5 / M;
            const glm::dvec3 toLight = center + (s - 0.5) * u + (t - 0.5) * v - P;
            const double d = glm::length(toLight);
            const glm::dvec3 L = toLight / d;
            I += (1.0 / M) * std::min(1.0, 1.0 / (d * d)) * std::max(glm::dot(emitterNormal, -L), 0.0) *
                 std::max(glm::dot(N, L), 0.0);
        }
        expectPixel(image, x, row, {I, I, I}, "rectangle light, 256 points");
    }
}

// Normals go through the inverse transpose of the object's transform. A plane
// facing (1, 0, 1)/√2, scaled [2, 1, 1], faces M⁻ᵀ·n ∝ (½, 0, 1): seen from +z
// under a light along −z, N·L = 1/√1.25. The matrix itself (M·n ∝ (2, 0, 1))
// would give 1/√5, and an unscaled normal 1/√2.
TEST_P(ClosedFormTest, ScaledNormalsUseTheInverseTranspose) {
    for (const char* method : kMethods) {
        const Image image = render(std::string(R"({"image": {"width": 16, "height": 16},
            "camera": {"projection": "orthographic", "position": [0, 0, 5], "height": 1},
            "lights": [{"type": "directional", "direction": [0, 0, -1]}],
            "objects": [{"type": "plane", "normal": [1, 0, 1], "size": 4, "transform": {"scale": [2, 1, 1]},
                         "material": {"ka": 0.1, "kd": 0.6, "ks": 0}}],
            "render": {"shading": ")") + method + R"("}})");
        const double I = 0.1 + 0.6 / std::sqrt(1.25);
        expectPixel(image, 8, 8, {I, I, I}, method);
    }
}

// The 8-bit path lets GL quantise; it must agree with round(255·I) of the
// float path: within half a step, plus the float path's own error (kGlTolerance,
// 0.003 of a step) for a value that sits on a rounding boundary.
TEST_P(ClosedFormGLTest, EightBitReadbackIsRoundedFloat) {
    const Scene scene = sceneFrom(R"({"image": {"width": 48, "height": 48}, "objects": [{"type": "sphere"}]})");
    GLRenderer& renderer = rendererFor(GetParam());
    const Image bytes = renderer.render(scene, Readback::ForOutput);
    const Image floats = renderer.render(scene, Readback::Float);
    ASSERT_EQ(bytes.pixels, Image::Pixels::Rgba8);
    int lit = 0;
    for (std::size_t i = 0; i < bytes.bytes.size(); ++i) {
        EXPECT_NEAR(bytes.bytes[i], 255.0 * floats.floats[i], 0.5 + 255.0 * kGlTolerance) << "value " << i;
        if (i % 4 == 0 && bytes.bytes[i] > 0) ++lit;
    }
    EXPECT_GT(lit, 400);
}

// The encodings, read back from the encoded file's bytes: a plane lit by the
// ambient term alone at several levels, from the linear segment of the sRGB
// curve (12.92·I below 0.0031308) to its power segment. With Ia = Od = 1 the
// shader's value is ka itself, as a float: off by its rounding, 6e-8 at most.
// So each stored integer must be the exact curve's value rounded: within half
// a step, plus that rounding carried through the curve's steepest slope
// (12.92 · 255 · 6e-8 = 2e-4 of a step; 65535 · 6e-8 = 0.004 of a 16-bit step).
// A truncating encoder, or a curve off by a part in a thousand, fails.
constexpr double kFloatRounding = 6e-8;

double exactSrgb(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

TEST_P(ClosedFormGLTest, EncodedBytesFollowTheExactCurves) {
    for (double ka : {0.002, 0.02, 0.18, 0.5, 0.93}) {
        for (const char* image : {R"("encoding": "srgb")", R"("format": "png16")"}) {
            std::ostringstream json;
            json << R"({"image": {"width": 8, "height": 8, )" << image << R"(},
                "camera": {"projection": "orthographic", "position": [0, 0, 5], "height": 1}, "ambient": 1, "lights": [],
                "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 4, "material": {"ka": )" << ka << "}}]}";
            const Scene scene = sceneFrom(json.str());
            const EncodedImage encoded = encodeImage(rendererFor(GetParam()).render(scene), scene.image);
            const test::DecodedImage decoded = test::decodeImage(encoded.bytes.data(), encoded.bytes.size(), "png");
            ASSERT_TRUE(decoded.ok);
            const bool srgb = scene.image.encoding == Encoding::Srgb;
            const double steps = srgb ? 255.0 : 65535.0;
            const double expected = steps * (srgb ? exactSrgb(ka) : ka);
            const double tolerance = 0.5 + steps * kFloatRounding * (srgb ? 12.92 : 1.0);
            // The decoder gives value / steps as a float: back to the stored integer.
            EXPECT_NEAR(std::round(decoded.at(4, 4, 0) * steps), expected, tolerance) << image << ", ka " << ka;
        }
    }
}

// MSAA averages coverage at silhouettes and leaves interiors alone.
TEST_P(ClosedFormGLTest, MultisamplingSmoothsOnlyEdges) {
    GLRenderer& renderer = rendererFor(GetParam());
    const char* base = R"({"image": {"width": 64, "height": 64, "samples": %S%}, "lights": [],
        "objects": [{"type": "sphere", "material": {"ka": 1, "color": 1}}]})";
    auto scene = [&](int samples) {
        std::string json = base;
        json.replace(json.find("%S%"), 3, std::to_string(samples));
        return sceneFrom(json);
    };
    const Image single = renderer.render(scene(1), Readback::Float);
    for (int samples : {2, 4, 8}) {
        if (samples > renderer.info().maxSamples) {
            EXPECT_THROW(renderer.render(scene(samples), Readback::Float), RenderError);
            continue;
        }
        const Image multi = renderer.render(scene(samples), Readback::Float);
        int partial = 0;
        for (int row = 0; row < 64; ++row) {
            for (int x = 0; x < 64; ++x) {
                const float v = multi.at(x, row, 0);
                if (v > 0.0f && v < 1.0f) ++partial;
            }
        }
        EXPECT_GT(partial, 50) << samples << " samples";  // the silhouette ring
        EXPECT_EQ(multi.at(32, 32, 0), single.at(32, 32, 0));
        EXPECT_EQ(multi.at(1, 1, 0), 0.0f);
    }
}

TEST_P(ClosedFormGLTest, TooManyTrianglesIsASceneError) {
    const std::unique_ptr<GLRenderer> small = rendererWithTriangleLimit(1000);
    const Scene scene = sceneFrom(R"({"image": {"width": 8, "height": 8},
        "objects": [{"type": "box"}, {"type": "sphere", "tessellation": 100}]})");
    try {
        small->render(scene);
        FAIL() << "expected a RenderError";
    } catch (const RenderError& error) {
        EXPECT_EQ(error.kind(), RenderError::Kind::Scene);
        EXPECT_EQ(error.pointer(), "/objects/1");
    }
    // And the renderer still works afterwards.
    const Image image = small->render(sceneFrom(R"({"image": {"width": 8, "height": 8},
        "objects": [{"type": "sphere", "tessellation": 8}]})"));
    EXPECT_GT(image.bytes[(4 * 8 + 4) * 4], 0);
}

// An object outside the view is neither drawn nor tessellated: a sphere far
// behind the camera at a level that alone would break the triangle limit.
// --max-lights sizes the general program's light arrays: a renderer checks
// at its start that the driver's uniform components hold them, and then
// draws that many. 64 lights of 0.01 along −z on a plane facing +z, kd = 1:
// I = 64 · 0.01 = 0.64 everywhere. A limit no driver holds is refused at the
// start, naming the flag, not when a program first fails to link.
TEST_P(ClosedFormGLTest, MaxLightsIsCheckedAgainstTheDriversUniforms) {
    ContextOptions options;
    options.backend = GetParam();
    GLRendererOptions general;
    general.specialise = false;
    general.warmUp = false;
    Limits limits;
    limits.maxLights = 64;
    GLRenderer renderer(options, limits, general);
    std::string lights;
    for (int i = 0; i < 64; ++i) {
        lights += std::string(i ? ", " : "") + R"({"type": "directional", "direction": [0, 0, -1], "intensity": 0.01})";
    }
    Limits parseLimits;
    parseLimits.maxLights = 64;
    ParseResult parsed = parseScene(R"({"image": {"width": 8, "height": 8},
        "camera": {"projection": "orthographic", "position": [0, 0, 5], "height": 1}, "lights": [)" + lights +
                                        R"(], "objects": [{"type": "plane", "normal": [0, 0, 1], "size": 4,
                                        "material": {"ka": 0, "kd": 1, "ks": 0}}], "render": {"shading": "phong"}})",
                                    parseLimits);
    ASSERT_TRUE(parsed.ok());
    const Image image = renderer.render(*parsed.scene, Readback::Float);
    expectPixel(image, 4, 4, {0.64, 0.64, 0.64}, "64 lights", kGlTolerance);

    limits.maxLights = 100000;
    try {
        GLRenderer tooMany(options, limits, general);
        ADD_FAILURE() << "a renderer started with light arrays no driver holds";
    } catch (const ContextError& error) {
        EXPECT_NE(std::string(error.what()).find("--max-lights 100000"), std::string::npos) << error.what();
    }
}

TEST_P(ClosedFormGLTest, ObjectsOutsideTheViewAreCulled) {
    const std::unique_ptr<GLRenderer> small = rendererWithTriangleLimit(20000);
    const Image image = small->render(sceneFrom(R"({"image": {"width": 16, "height": 16}, "lights": [],
        "objects": [{"type": "sphere", "tessellation": 16, "material": {"ka": 1}},
                    {"type": "sphere", "center": [0, 0, 50], "tessellation": 400}]})"), Readback::Float);
    EXPECT_NEAR(image.at(8, 8, 0), 1.0, kGlTolerance);  // the visible sphere, ambient only
    // Move the big one into view and the limit applies.
    EXPECT_THROW(small->render(sceneFrom(R"({"image": {"width": 16, "height": 16},
        "objects": [{"type": "sphere", "tessellation": 400}]})")), RenderError);
}

INSTANTIATE_TEST_SUITE_P(GL, ClosedFormTest, testing::Values("egl", "osmesa"),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });
INSTANTIATE_TEST_SUITE_P(Reference, ClosedFormTest, testing::Values("reference"),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });
INSTANTIATE_TEST_SUITE_P(Backends, ClosedFormGLTest, testing::Values(Backend::Egl, Backend::OsMesa),
                         test::backendName);

}  // namespace
}  // namespace phongd
