#include "CostEstimate.h"

#include "FrameAnalysis.h"
#include "GlCostConstants.h"

#include "RenderError.h"
#include "AreaLightSampling.h"
#include "MeshFacts.h"
#include "ShapeTraits.h"
#include "Tessellation.h"
#include "ViewTransform.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

namespace phongd {

namespace {

// The reference, per core: a pixel's fixed cost (its centre ray, the
// silhouette data), a ray's, its test against one primitive (a mesh: per BVH
// level), and the shading of a hit per light; an area light is integrated
// along the boundary of its visible part and by cubature for its highlight,
// some 100 to 300 points a hit (docs/scenes/light-*.json: 11 to 17 µs a hit
// of one core's time on a loaded 2-core machine).
constexpr double kReferencePixelNs = 300.0;
constexpr double kRayNs = 30.0;
constexpr double kRayObjectNs = 20.0;
constexpr double kRayShadeLightNs = 100.0;
constexpr double kRayShadeAreaLightNs = 15000.0;


// The pixels a mesh's triangles cover, each counted as often as it is drawn:
// the sum over its triangles of each one's area on screen, bounded by the
// image, halved for the back faces a closed mesh culls. Triangles stacked on
// one another (the same pixels drawn 200,000 times) count every layer, which
// no bounding volume can see. A pass over the vertices and one over the
// triangles: some ns each, against the tens a triangle costs to draw.
double drawnMeshPixels(const TriangleMesh& mesh, const glm::dmat4& worldFromObject, const ViewTransform& view,
                       int width, int height) {
    const double image = double(width) * height;
    const glm::dmat4 clipFromObject = view.clipFromWorld() * worldFromObject;
    // Per vertex its pixel position, or NaN where it lies behind the eye
    // plane (a triangle through it may cover anything up to the whole image).
    std::vector<glm::dvec2> pixel(mesh.positions.size() / 3);
    for (std::size_t v = 0; v < pixel.size(); ++v) {
        const glm::dvec4 clip =
            clipFromObject * glm::dvec4(mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2], 1.0);
        pixel[v] = clip.w > 1e-9 ? glm::dvec2((clip.x / clip.w + 1.0) * 0.5 * width, (clip.y / clip.w + 1.0) * 0.5 * height)
                                 : glm::dvec2(std::nan(""));
    }
    double drawn = 0.0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::dvec2 a = pixel[mesh.indices[t]], b = pixel[mesh.indices[t + 1]], c = pixel[mesh.indices[t + 2]];
        if (std::isnan(a.x) || std::isnan(b.x) || std::isnan(c.x)) {
            drawn += image;
            continue;
        }
        // Its area, and that of its bounding box cut to the image: the smaller bounds what it covers.
        const double area = 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
        const double x0 = std::clamp(std::min({a.x, b.x, c.x}), 0.0, double(width));
        const double x1 = std::clamp(std::max({a.x, b.x, c.x}), 0.0, double(width));
        const double y0 = std::clamp(std::min({a.y, b.y, c.y}), 0.0, double(height));
        const double y1 = std::clamp(std::max({a.y, b.y, c.y}), 0.0, double(height));
        drawn += std::min(area, (x1 - x0) * (y1 - y0));
    }
    return drawn / 2.0;
}

// Pixels the object may cover, from its bounding sphere's projection (the
// whole image where the camera is in it or near), times how many layers of
// itself a ray crosses (meshes: their area over the bounding disk's, once
// back faces are culled).
double boundPixels(const Object& object, const BoundingSphere& bound, const Camera& camera, int width, int height) {
    const double image = double(width) * height;
    double radiusPixels;
    if (camera.projection == Projection::Orthographic) {
        radiusPixels = bound.radius / (camera.height / 2.0) * (height / 2.0);
    } else {
        const glm::dvec3 view = glm::normalize(camera.target - camera.position);
        const double depth = glm::dot(bound.center - camera.position, view);
        if (depth - bound.radius <= camera.nearPlane) return image;
        const double apparent = bound.radius / std::sqrt(std::max(depth * depth - bound.radius * bound.radius, 1e-30));
        radiusPixels = apparent / std::tan(glm::radians(camera.fovY) / 2.0) * (height / 2.0);
    }
    double layers = 1.0;
    if (auto mesh = std::get_if<TriangleMesh>(&object.shape)) {
        // Its triangles' area, measured once per mesh and kept (MeshFacts.h).
        const double area =
            worldMeshFacts(MeshFactsCache::shared().facts(*mesh), *mesh, object.worldFromObject).area;
        if (bound.radius > 0.0) layers = std::max(1.0, area / (2.0 * 3.141592653589793 * bound.radius * bound.radius));
    }
    const double disk = 3.141592653589793 * radiusPixels * radiusPixels;
    return std::min(disk, image) * layers;
}

// What a mesh's parts and base-colour textures add to its frame: `pixels`
// are the fragments it may cover, shared among its parts by their triangles.
// A texture is drawn only where the mesh has texture coordinates.
double partsAndTexturesNs(const Object& object, double pixels) {
    const auto* mesh = std::get_if<TriangleMesh>(&object.shape);
    if (!mesh) return 0.0;
    double ns = kPartNs * double(std::max<std::size_t>(mesh->parts.size(), 1) - 1);
    if (mesh->texcoords.empty()) return ns;
    const double triangles = double(mesh->indices.size() / 3);
    auto textured = [&](const Material& material, double share) {
        if (!material.colorTexture) return;
        const Texture& texture = *material.colorTexture;
        ns += kTexelUploadNs * double(texture.width) * double(texture.height) + kTexturedFragmentNs * pixels * share;
    };
    if (mesh->parts.empty()) textured(object.material, 1.0);
    for (const MeshPart& part : mesh->parts) textured(part.material, triangles > 0.0 ? double(part.triangleCount) / triangles : 0.0);
    return ns;
}

}  // namespace

int lightEvaluations(const Light& light, std::size_t index, const ScenePlan& plan) {
    return std::holds_alternative<AreaLight>(light) ? plan.areaSamples(index) : 1;
}

GlWork objectGlWork(double pixels, ShadingMethod method, long long triangles, double evaluations) {
    GlWork work;
    work.draws = 1.0;
    work.fragments = pixels;
    work.triangles = double(triangles);
    // Vertex shader runs: a flat form has three vertices of its own a
    // triangle; a shared one about one for two triangles, but llvmpipe's
    // vertex cache spares few re-runs: on the calibration frames Gouraud at
    // level 128 under a 64-point light costs 0.21 to 0.78 (median 0.37) of
    // flat's, about one run a triangle.
    work.vertices = (method == ShadingMethod::Flat ? 3.0 : 1.0) * double(triangles);
    if (method == ShadingMethod::Phong) {
        work.fragmentLightEvaluations = pixels * evaluations;
        // The fragments a triangle's edges add, where it covers pixels at all
        // (a triangle smaller than a pixel mostly covers none): about its front
        // half of the triangles, at most one for each pixel.
        work.triangleLightEvaluations = std::min(double(triangles) / 2.0, pixels) * evaluations;
    } else {
        work.vertexLightEvaluations = work.vertices * evaluations;
    }
    return work;
}

double glWorkNs(const GlWork& work) {
    return kFrameNs * work.frames + kPixelNs * work.pixels + kDrawNs * work.draws + kFragmentNs * work.fragments +
           kFragmentLightNs * work.fragmentLightEvaluations + kTriangleLightNs * work.triangleLightEvaluations +
           kTriangleNs * work.triangles + kVertexNs * work.vertices + kVertexLightNs * work.vertexLightEvaluations;
}

GlWork& GlWork::operator+=(const GlWork& other) {
    frames += other.frames;
    pixels += other.pixels;
    draws += other.draws;
    fragments += other.fragments;
    fragmentLightEvaluations += other.fragmentLightEvaluations;
    triangleLightEvaluations += other.triangleLightEvaluations;
    triangles += other.triangles;
    vertices += other.vertices;
    vertexLightEvaluations += other.vertexLightEvaluations;
    return *this;
}

ObjectCost objectGlCost(const Object& object, double pixels, ShadingMethod method, long long triangles,
                        double evaluations) {
    const GlWork work = objectGlWork(pixels, method, triangles, evaluations);
    // The fragment side (with the draw call's fixed part) and the vertex side,
    // apart: a frame drawn in bands redoes the vertex side in each (GLRenderer.cpp).
    const double fragmentNs = kDrawNs * work.draws + kFragmentNs * work.fragments +
                              kFragmentLightNs * work.fragmentLightEvaluations +
                              kTriangleLightNs * work.triangleLightEvaluations;
    const double vertexNs = kTriangleNs * work.triangles + kVertexNs * work.vertices + kVertexLightNs * work.vertexLightEvaluations;
    const double partNs = partsAndTexturesNs(object, pixels);
    ObjectCost cost;
    cost.work = work;
    cost.vertexMs = vertexNs * 1e-6;
    cost.fragmentMs = fragmentNs * 1e-6;
    cost.partMs = partNs * 1e-6;
    cost.totalMs = (fragmentNs + vertexNs + partNs) * 1e-6;
    return cost;
}

double projectedPixels(const Object& object, const BoundingSphere& bound, const Camera& camera,
                       const ViewTransform& transform, int width, int height) {
    const double estimate = boundPixels(object, bound, camera, width, height);
    if (auto mesh = std::get_if<TriangleMesh>(&object.shape)) {
        // Kept with the mesh for the views it was last seen in: a repeated
        // frame does not walk its triangles again.
        const double drawn = MeshFactsCache::shared().coveredPixels(
            *mesh, transform.clipFromWorld() * object.worldFromObject, width, height,
            [&] { return drawnMeshPixels(*mesh, object.worldFromObject, transform, width, height); });
        return std::max(estimate, drawn);
    }
    return estimate;
}

CostEstimate estimateCost(const Scene& scene, const Limits& limits, int referenceThreads, int referenceSamples) {
    const FrameAnalysis analysis = analyseFrame(scene, limits);
    return estimateCost(scene, analysis, planScene(scene, analysis), referenceThreads, referenceSamples);
}

CostEstimate estimateCost(const Scene& scene, const FrameAnalysis& analysis, const ScenePlan& plan,
                          int referenceThreads, int referenceSamples) {
    CostEstimate cost;
    const int width = scene.image.width, height = scene.image.height;
    cost.pixels = double(width) * height;

    double evaluations = 0.0;
    std::size_t heaviestLight = 0;
    int heaviestSamples = 0;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const int n = lightEvaluations(scene.lights[i], i, plan);
        evaluations += n;
        if (n > heaviestSamples) {
            heaviestSamples = n;
            heaviestLight = i;
        }
    }
    cost.lightEvaluations = evaluations;

    cost.objectGlMs.assign(scene.objects.size(), 0.0);
    cost.objectVertexMs.assign(scene.objects.size(), 0.0);
    double coverage = 0.0;  // image fractions, summed over objects: the reference's hits per ray
    double rayObjectNs = 0.0;
    std::size_t heaviestObject = 0;
    double heaviestVertexMs = 0.0;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        if (!analysis.objects[i].visible) continue;
        const int level = plan.objects[i].level;
        const long long triangles = triangleCount(object.shape, level);
        cost.triangles += triangles;
        const double pixels = analysis.objects[i].pixels;
        cost.fragments += pixels;
        coverage += std::min(pixels / cost.pixels, 1.0);

        const ObjectCost drawn = objectGlCost(object, pixels, plan.objects[i].method, triangles, evaluations);
        cost.work += drawn.work;
        cost.objectVertexMs[i] = drawn.vertexMs;
        cost.objectGlMs[i] = drawn.totalMs;
        cost.glPartMs += drawn.partMs;
        cost.glFragmentMs += drawn.fragmentMs;
        cost.glVertexMs += drawn.vertexMs;
        if (cost.objectVertexMs[i] > heaviestVertexMs) {
            heaviestVertexMs = cost.objectVertexMs[i];
            heaviestObject = i;
        }
        rayObjectNs += kRayObjectNs * rayTests(object.shape, triangles);
    }
    cost.work.frames = 1.0;
    cost.work.pixels = cost.pixels;
    cost.glMs = glWorkNs(cost.work) * 1e-6 + cost.glPartMs;

    // The pointer names what to reduce: the triangles where they dominate,
    // else the area light with the most samples where lights dominate the
    // fragments, else the image.
    if (cost.glVertexMs > cost.glFragmentMs) {
        cost.glPointer = "/objects/" + std::to_string(heaviestObject);
    } else if (heaviestSamples > 1 && kFragmentLightNs * evaluations > kFragmentNs) {
        cost.glPointer = "/lights/" + std::to_string(heaviestLight) + "/samples";
    } else {
        cost.glPointer = "/image";
    }

    // The reference: N×N rays a pixel (and one more at its centre when N > 1),
    // each tested against every object, shaded where it hits.
    const int n = referenceSamples > 0 ? referenceSamples : std::max(scene.render.referenceSamples, 1);
    const double raysPerPixel = n == 1 ? 1.0 : double(n) * n + 1.0;
    double shadeNs = 0.0;
    for (const Light& light : scene.lights) {
        shadeNs += std::holds_alternative<AreaLight>(light) ? kRayShadeAreaLightNs : kRayShadeLightNs;
    }
    const double perRayNs = kRayNs + rayObjectNs + std::min(coverage, 1.0) * shadeNs;
    const int threads =
        referenceThreads > 0 ? referenceThreads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    cost.referenceMs = cost.pixels * (kReferencePixelNs + raysPerPixel * perRayNs) * 1e-6 / threads;
    cost.referencePointer = n > 1 ? "/render/reference_samples" : "/image";
    return cost;
}

}  // namespace phongd
