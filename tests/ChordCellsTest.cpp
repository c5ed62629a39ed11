// The chord's bound cell by cell (plan/ChordCells.h) against the quantity it
// bounds: at every point of the surface, what the chord can cost there with
// that point's own normal, light and eye directions (the local product of
// ChordCells.cpp's argument, with no cell to spread over). Random spheres,
// circular cylinders and tori, lights and views; the cells must bound the
// largest local product over dense samples of the surface, and come out
// below the bound over the whole object on most.
#include "ChordCells.h"
#include "ChordError.h"
#include "ErrorModel.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace phongd {
namespace {

constexpr double kCellsPi = glm::pi<double>();

struct SampledPoint {
    glm::dvec3 position, normal;
};

// Dense samples of the primitive's curved surface in its own parameters,
// in the world (the transforms here keep angles).
std::vector<SampledPoint> sampledSurface(const Object& object, int around, int along) {
    const glm::dmat3 linear(object.worldFromObject);
    auto place = [&](const glm::dvec3& p, const glm::dvec3& n) {
        return SampledPoint{glm::dvec3(object.worldFromObject * glm::dvec4(p, 1.0)), glm::normalize(linear * n)};
    };
    std::vector<SampledPoint> points;
    for (int j = 0; j <= along; ++j) {
        const double t = double(j) / along;
        for (int i = 0; i < around; ++i) {
            const double u = 2.0 * kCellsPi * (i + 0.5 * (j % 2)) / around;
            if (const auto* sphere = std::get_if<Sphere>(&object.shape)) {
                const double polar = kCellsPi * t;
                const glm::dvec3 n(std::sin(polar) * std::cos(u), std::cos(polar), std::sin(polar) * std::sin(u));
                points.push_back(place(sphere->center + sphere->radius * n, n));
            } else if (const auto* cylinder = std::get_if<Cylinder>(&object.shape)) {
                const glm::dvec3 n(std::cos(u), 0.0, std::sin(u));
                points.push_back(place(cylinder->center + cylinder->radius * n + glm::dvec3(0.0, (t - 0.5) * cylinder->height, 0.0), n));
            } else if (const auto* torus = std::get_if<Torus>(&object.shape)) {
                const double v = 2.0 * kCellsPi * t;
                const glm::dvec3 n(std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u));
                const double ring = torus->majorRadius + torus->minorRadius * std::cos(v);
                points.push_back(place(torus->center + glm::dvec3(ring * std::cos(u), torus->minorRadius * std::sin(v), ring * std::sin(u)), n));
            }
        }
    }
    return points;
}

// What the chord can cost at one point, for triangles `depth` inside the
// surface: its normal turn φ at the point's own elevation, and the diffuse
// and highlight slopes over the angles its own N, L and V reach as N turns
// by φ and L by what it turns from P to P'. Every light of the view is a
// point or a directional one here.
double localProduct(const ObjectAtView& view, const Scene& scene, const SampledPoint& p, const glm::dvec3& eye,
                    bool orthographic, const glm::dvec3& viewDirection, double depth, double lowest) {
    const glm::dvec3 N = p.normal;
    const glm::dvec3 V = orthographic ? -viewDirection : glm::normalize(eye - p.position);
    double elevation = glm::dot(N, V);
    if (std::holds_alternative<Cylinder>(scene.objects[0].shape)) {
        // The ray's elevation within the cross-section (ChordError.cpp).
        const glm::dvec3 axis = glm::normalize(glm::dmat3(scene.objects[0].worldFromObject)[1]);
        const glm::dvec3 across = V - glm::dot(V, axis) * axis;
        if (glm::length(across) < 1e-9) return 0.0;
        elevation = glm::dot(N, glm::normalize(across));
    }
    if (glm::dot(N, V) <= 0.0 || elevation < lowest) return 0.0;  // faces away, or no interior pixel
    const double phi = chordNormalAngleOver(elevation, elevation, depth, view.chordOnCircle);
    const double apart = std::min((phi + depth) * view.chordPathUnit, 2.0 * view.boundRadius);
    const double n = std::max(view.shininess, 1.0);
    double total = 0.0;
    for (const LightAtObject& light : view.lights) {
        const Light& source = scene.lights[static_cast<std::size_t>(light.light)];
        glm::dvec3 L;
        if (const auto* directional = std::get_if<DirectionalLight>(&source)) L = -glm::normalize(directional->direction);
        else L = glm::normalize(std::get<PointLight>(source).position - p.position);
        const double turn = apart * light.lightRate;
        const double theta = std::acos(std::clamp(glm::dot(N, L), -1.0, 1.0)), moved = phi + turn;
        const double litHigh = std::cos(std::max(0.0, theta - moved));
        if (litHigh <= 0.0) continue;
        const double litLow = std::cos(std::min(kCellsPi, theta + moved));
        total += light.diffuse * (moved * (litLow <= 0.0 ? 1.0 : std::sqrt(1.0 - litLow * litLow)) +
                                  apart * light.attenuationRate * litHigh);
        if (light.specular <= 0.0) continue;
        double lobe, lobeMoved;
        if (view.blinn) {
            lobe = std::acos(std::clamp(glm::dot(N, glm::normalize(L + V)), -1.0, 1.0));
            const double psi = std::acos(std::clamp(glm::dot(L, V), -1.0, 1.0)) + turn;
            lobeMoved = phi + (psi < kCellsPi ? turn / (2.0 * std::cos(psi / 2.0)) : kCellsPi);
        } else {
            lobe = std::acos(std::clamp(glm::dot(2.0 * glm::dot(N, L) * N - L, V), -1.0, 1.0));
            lobeMoved = 2.0 * phi + turn;
        }
        lobeMoved = std::min(lobeMoved, kCellsPi);
        const double lobeHigh = std::cos(std::max(0.0, lobe - lobeMoved));
        if (lobeHigh <= 0.0) continue;
        const double lobeLow = std::cos(std::min(kCellsPi, lobe + lobeMoved));
        total += light.specular * (lobeMoved * lobeSlopeOver(n, lobeLow, lobeHigh) +
                                   apart * light.attenuationRate * std::pow(lobeHigh, n));
    }
    return total;
}

std::string vec(const glm::dvec3& v) {
    std::ostringstream out;
    out << "[" << v.x << ", " << v.y << ", " << v.z << "]";
    return out.str();
}

TEST(ChordCellsTest, BoundsTheLocalProductAtEverySampledPoint) {
    std::mt19937_64 random(20261221);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto direction = [&] {
        const double z = 2.0 * unit(random) - 1.0, a = 2.0 * kCellsPi * unit(random);
        const double r = std::sqrt(1.0 - z * z);
        return glm::dvec3(r * std::cos(a), r * std::sin(a), z);
    };
    const char* kinds[] = {"sphere", "cylinder", "torus"};
    int cases = 0, tighter = 0;
    double closest = 0.0;
    for (int c = 0; c < 90; ++c) {
        const std::string kind = kinds[c % 3];
        const bool orthographic = unit(random) < 0.3, blinn = unit(random) < 0.3;
        const glm::dvec3 eye = (3.0 + 5.0 * unit(random)) * direction();
        std::string shape;
        if (kind == "sphere") shape = R"("type": "sphere", "radius": )" + std::to_string(0.5 + unit(random));
        else if (kind == "cylinder")
            shape = R"("type": "cylinder", "radius": )" + std::to_string(0.3 + 0.6 * unit(random)) +
                    R"(, "height": )" + std::to_string(0.5 + 1.5 * unit(random));
        else
            shape = R"("type": "torus", "major_radius": )" + std::to_string(0.7 + 0.5 * unit(random)) +
                    R"(, "minor_radius": )" + std::to_string(0.15 + 0.35 * unit(random));
        std::string lights;
        const int lightCount = 1 + c % 3;
        for (int l = 0; l < lightCount; ++l) {
            if (!lights.empty()) lights += ", ";
            // Point lights from just beside the object to far off: where L
            // turns most across a cell.
            if (unit(random) < 0.4) lights += R"({"type": "directional", "direction": )" + vec(direction()) + "}";
            else lights += R"({"type": "point", "position": )" + vec((1.8 + 4.0 * unit(random)) * direction()) + "}";
        }
        const glm::dvec3 rotate = 90.0 * direction();
        const std::string material = R"("material": {"kd": )" + std::to_string(unit(random)) + R"(, "ks": )" +
                                     std::to_string(unit(random)) + R"(, "shininess": )" +
                                     std::to_string(std::pow(200.0, unit(random))) + "}";
        auto sceneWith = [&](const std::string& withLights) {
            return test::sceneFrom(
                R"({"image": {"width": 256, "height": 256},
                    "camera": {"projection": ")" + std::string(orthographic ? "orthographic" : "perspective") +
                R"(", "position": )" + vec(eye) + R"(, "height": 3},
                    "render": {"specular": ")" + std::string(blinn ? "blinn" : "phong") + R"("},
                    "lights": [)" + withLights + R"(],
                    "objects": [{)" + shape + R"(, "transform": {"rotate": )" + vec(rotate) + "}, " + material + "}]}");
        };
        // Every other case, a light just off the surface (0.01 … 0.1 from a
        // point of it): its direction turns across one cell by more than the
        // cell's normals do.
        if (c % 2 == 0) {
            const std::vector<SampledPoint> near = sampledSurface(sceneWith(lights).objects[0], 16, 8);
            const SampledPoint& at = near[std::size_t(unit(random) * double(near.size())) % near.size()];
            lights += R"(, {"type": "point", "position": )" + vec(at.position + (0.01 + 0.09 * unit(random)) * at.normal) + "}";
        }
        const Scene scene = sceneWith(lights);
        const Object& object = scene.objects[0];
        const ObjectAtView view = describeObject(scene, object, 512);
        SCOPED_TRACE("case " + std::to_string(c) + ": " + kind);
        ASSERT_FALSE(view.chordCells.empty());
        const ViewTransform transform = makeViewTransform(scene.camera, scene.image.width, scene.image.height);
        const double lowest = lowestInteriorElevation(view.grazingPixels);
        const std::vector<SampledPoint> points = sampledSurface(object, 240, 120);
        for (const double depth : {3e-4, 3e-3, 3e-2}) {
            const ChordError cells = cellwiseChordError(view, depth, 0.0);
            double largest = 0.0;
            for (const SampledPoint& p : points) {
                largest = std::max(largest, localProduct(view, scene, p, transform.eye, orthographic,
                                                         transform.viewDirection, depth, lowest));
            }
            ASSERT_GE(cells.diffuse + cells.specular, largest * (1.0 - 1e-9)) << "depth " << depth;
            if (largest > 0.0) closest = std::max(closest, largest / (cells.diffuse + cells.specular));
        }
        // Against the bound over the whole object, at a level of its own.
        ObjectAtView whole = view;
        whole.chordCells = {};
        const double both = [&] { const ChordError e = chordError(view, object.shape, 24); return e.diffuse + e.specular; }();
        const double alone = [&] { const ChordError e = chordError(whole, object.shape, 24); return e.diffuse + e.specular; }();
        EXPECT_LE(both, alone);
        ++cases;
        if (both < alone) ++tighter;
    }
    // Tight as well as safe: the cells' own extent costs little where the
    // grid is fine against the object's lights.
    EXPECT_GT(closest, 0.5);
    // Below the bound over the whole object on many (44 of these 90), not
    // all: where the most grazing band holds a highlight's flank the two
    // agree, and the whole object's cap on R·V by elevation can be the lower.
    // (49 of 90 with 64 times the cells; they are as few as kCellLightBudget
    // says so that planning a large sphere stays near a tenth of a
    // millisecond, and fewer cells are wider, so more often no tighter.)
    EXPECT_GE(5 * tighter, 2 * cases) << tighter << " of " << cases;
}

}  // namespace
}  // namespace phongd
