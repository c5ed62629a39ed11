#include "ReferenceRenderer.h"

#include "Illumination.h"
#include "RayGeometry.h"
#include "RenderError.h"
#include "Texture.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

namespace phongd {

namespace {

constexpr int kMaxTile = 16;  // pixels a side

using reference::Hit;
using reference::Ray;

// The camera as rays: the basis of glm::lookAt and the extent of the
// projections the GL path uses, so both sample the same pixel centres.
struct RayCamera {
    glm::dvec3 eye, forward, right, up;
    double halfWidth, halfHeight;  // at distance 1 (perspective) or in world units (orthographic)
    bool orthographic;
    double nearPlane, farPlane;

    RayCamera(const Camera& camera, int width, int height) {
        eye = camera.position;
        forward = glm::normalize(camera.target - camera.position);
        right = glm::normalize(glm::cross(forward, camera.up));
        up = glm::cross(right, forward);
        orthographic = camera.projection == Projection::Orthographic;
        const double aspect = double(width) / double(height);
        halfHeight = orthographic ? camera.height / 2.0 : std::tan(glm::radians(camera.fovY) / 2.0);
        halfWidth = halfHeight * aspect;
        nearPlane = camera.nearPlane;
        farPlane = camera.farPlane;
    }

    // (x, y) in normalised device coordinates, [-1, 1], y up.
    Ray ray(double x, double y) const {
        if (orthographic) return {eye + x * halfWidth * right + y * halfHeight * up, forward};
        return {eye, glm::normalize(forward + x * halfWidth * right + y * halfHeight * up)};
    }

    // GL clips at the near and far planes, which are planes of constant view
    // depth: the ray's t range that lies between them.
    void clip(const Ray& r, double& tMin, double& tMax) const {
        const double depthPerT = glm::dot(r.direction, forward);
        tMin = nearPlane / depthPerT;
        tMax = farPlane / depthPerT;
    }
};

// The part of a mesh that holds a triangle: the last that starts at or before it.
std::size_t partOf(const std::vector<MeshPart>& parts, std::size_t triangle) {
    const auto after = std::upper_bound(parts.begin(), parts.end(), triangle,
                                        [](std::size_t t, const MeshPart& part) { return t < part.firstTriangle; });
    return after == parts.begin() ? 0 : std::size_t(after - parts.begin()) - 1;
}

// The material at the hit: its part's, with Od = color × the texel there
// (sampled by the specification of Texture.h).
Material surfaceMaterial(const Object& object, const Hit& hit) {
    Material material = object.material;
    const auto* mesh = std::get_if<TriangleMesh>(&object.shape);
    if (mesh && !mesh->parts.empty()) material = mesh->parts[partOf(mesh->parts, hit.triangle)].material;
    // A texture without texture coordinates to read it by is not drawn.
    if (material.colorTexture && mesh && !mesh->texcoords.empty()) {
        material.color *= sampleTexture(*material.colorTexture, hit.texcoord);
    }
    return material;
}

// Which part of its object a hit is on: 0 for a shape of one part.
int partAt(const Scene& scene, const Hit& hit) {
    const auto* mesh = std::get_if<TriangleMesh>(&scene.objects[std::size_t(hit.object)].shape);
    return mesh && !mesh->parts.empty() ? int(partOf(mesh->parts, hit.triangle)) : 0;
}

glm::dvec3 viewerAt(const RayCamera& camera, const Hit& hit) {
    return camera.orthographic ? -camera.forward : glm::normalize(camera.eye - hit.position);
}

// N as the lighting sees it at the hit, seen along V.
glm::dvec3 shadingNormal(const Scene& scene, const Hit& hit, const glm::dvec3& V) {
    // A zero (degenerate) mesh normal faces the viewer, as on the GL path.
    glm::dvec3 N = glm::length(hit.normal) > 0.0 ? hit.normal : V;
    // Seen from its back: two-sided lighting flips N.
    if (scene.render.twoSided && glm::dot(hit.geometricNormal, V) < 0.0) N = -N;
    return N;
}

glm::dvec3 shade(const Scene& scene, const RayCamera& camera, const Hit& hit) {
    const glm::dvec3 V = viewerAt(camera, hit);
    return reference::illuminate(scene, surfaceMaterial(scene.objects[static_cast<std::size_t>(hit.object)], hit),
                                 hit.position, shadingNormal(scene, hit, V), V);
}

// Which lights (a bit each, the first 64 of scene.lights) are above the
// hit's horizon, and which of them have a highlight that steps there: the
// terminator's discontinuity. Like conesHolding, only what the comparison
// leaves out depends on it.
void horizonsAt(const Scene& scene, const RayCamera& camera, const Hit& hit, std::uint64_t& lit, std::uint64_t& stepping) {
    const glm::dvec3 V = viewerAt(camera, hit);
    const glm::dvec3 N = shadingNormal(scene, hit, V);
    const Material material = surfaceMaterial(scene.objects[static_cast<std::size_t>(hit.object)], hit);
    lit = stepping = 0;
    for (std::size_t i = 0; i < std::min<std::size_t>(scene.lights.size(), 64); ++i) {
        const reference::HorizonHighlight horizon = reference::horizonHighlight(scene, material, scene.lights[i], hit.position, N, V);
        if (horizon.NdotL > 0.0) lit |= std::uint64_t(1) << i;
        if (horizon.step > 0.0) stepping |= std::uint64_t(1) << i;
    }
}

// Which spot lights' cones hold the point, a bit per spot light in the
// order of scene.lights (the first 64): the light's own discontinuity. Only
// what the comparison leaves out depends on it, never a pixel's value.
std::uint64_t conesHolding(const Scene& scene, const glm::dvec3& P) {
    std::uint64_t cones = 0;
    int bit = 0;
    for (const Light& light : scene.lights) {
        const auto* spot = std::get_if<SpotLight>(&light);
        if (!spot) continue;
        if (bit < 64) {
            const glm::dvec3 toPoint = P - spot->position;
            const double length = glm::length(toPoint);
            const bool inside = length > 0.0 && glm::dot(toPoint / length, glm::normalize(spot->direction)) >=
                                                    std::cos(glm::radians(spot->cutoff));
            if (inside) cones |= std::uint64_t(1) << bit;
        }
        ++bit;
    }
    return cones;
}

// True at each pixel of a w × h frame (rows top-down) where `alone(here)`
// holds, or `differs(here, there)` for one of its 8 neighbours: the edges
// both masks below are made of.
template <class Alone, class Differs>
std::vector<bool> edgeMask(int w, int h, Alone alone, Differs differs) {
    std::vector<bool> mask(static_cast<std::size_t>(w) * h, false);
    for (int row = 0; row < h; ++row) {
        for (int x = 0; x < w; ++x) {
            const std::size_t here = static_cast<std::size_t>(row) * w + x;
            bool edge = alone(here);
            for (int dy = -1; dy <= 1 && !edge; ++dy) {
                for (int dx = -1; dx <= 1 && !edge; ++dx) {
                    const int nx = x + dx, ny = row + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    edge = differs(here, static_cast<std::size_t>(ny) * w + nx);
                }
            }
            mask[here] = edge;
        }
    }
    return mask;
}

}  // namespace

std::vector<bool> ReferenceFrame::lightEdgeMask() const {
    if (conesAtCentre.empty() && litAtCentre.empty()) {
        return std::vector<bool>(static_cast<std::size_t>(image.width) * image.height, false);
    }
    return edgeMask(
        image.width, image.height, [](std::size_t) { return false; },
        [&](std::size_t here, std::size_t there) {
            if (!conesAtCentre.empty() && conesAtCentre[there] != conesAtCentre[here]) return true;
            // A light on whose horizon the two lie, with a highlight that steps on one of them.
            return !litAtCentre.empty() && ((litAtCentre[there] ^ litAtCentre[here]) &
                                            (horizonStepAtCentre[there] | horizonStepAtCentre[here])) != 0;
        });
}

std::vector<bool> ReferenceFrame::notInteriorMask() const {
    std::vector<bool> mask = silhouetteMask();
    const std::vector<bool> edges = lightEdgeMask();
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] || edges[i];
    return mask;
}

long ReferenceFrame::ringIndex(int x, int row) const {
    const int w = image.width, h = image.height;
    if (x < -1 || x > w || row < -1 || row > h) return -1;
    if (row == -1) return x + 1;                        // above: w + 2 centres
    if (row == h) return (w + 2) + (x + 1);             // below
    if (x == -1) return 2 * (w + 2) + row;              // left: h centres
    if (x == w) return 2 * (w + 2) + h + row;           // right
    return -1;
}

std::vector<bool> ReferenceFrame::silhouetteMask() const {
    const float creaseCosine = 0.9063f;  // cos 25°
    auto differs = [&](int object, int part, const glm::vec3& normal, std::size_t here) {
        return object != objectAtCentre[here] || part != partAtCentre[here] ||
               glm::dot(normal, normalAtCentre[here]) < creaseCosine;
    };
    std::vector<bool> mask = edgeMask(
        image.width, image.height,
        // Background pixels are no surface's interior.
        [&](std::size_t here) { return objectAtCentre[here] < 0; },
        [&](std::size_t here, std::size_t there) {
            return differs(objectAtCentre[there], partAtCentre[there], normalAtCentre[there], here);
        });
    if (objectBeyondFrame.empty()) return mask;
    // The frame's border pixels against their neighbours just outside it.
    const int w = image.width, h = image.height;
    for (int row = 0; row < h; ++row) {
        for (int x = 0; x < w; ++x) {
            if (row != 0 && row != h - 1 && x != 0 && x != w - 1) continue;
            const std::size_t here = static_cast<std::size_t>(row) * w + x;
            for (int dy = -1; dy <= 1 && !mask[here]; ++dy) {
                for (int dx = -1; dx <= 1 && !mask[here]; ++dx) {
                    const long ring = ringIndex(x + dx, row + dy);
                    if (ring < 0) continue;
                    mask[here] = differs(objectBeyondFrame[std::size_t(ring)], partBeyondFrame[std::size_t(ring)],
                                         normalBeyondFrame[std::size_t(ring)], here);
                }
            }
        }
    }
    return mask;
}

ReferenceFrame renderReference(const Scene& scene, int samplesPerAxis, int threads,
                               const RenderControl& control, std::optional<PredictedWork> predicted) {
    const auto start = std::chrono::steady_clock::now();
    const int w = scene.image.width, h = scene.image.height;
    const int n = samplesPerAxis > 0 ? samplesPerAxis : std::max(scene.render.referenceSamples, 1);
    const int workers = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    int tile = kMaxTile;
    if (predicted) {
        refuseIfHopeless(predicted->ms, samplesPerAxis > 0 ? "/image" : predicted->pointer, control,
                         "the reference render");
        const double pixelMsPerCore = predicted->ms * workers / std::max(double(w) * h, 1.0);
        tile = std::clamp(int(std::sqrt(kChunkMs / std::max(pixelMsPerCore, 1e-9))), 1, kMaxTile);
    }
    const RayCamera camera(scene.camera, w, h);
    const reference::RayGeometry geometry(scene);

    ReferenceFrame frame;
    frame.image.width = w;
    frame.image.height = h;
    frame.image.pixels = Image::Pixels::RgbaFloat;
    frame.image.floats.assign(static_cast<std::size_t>(w) * h * 4, 1.0f);
    frame.objectAtCentre.assign(static_cast<std::size_t>(w) * h, -1);
    frame.partAtCentre.assign(static_cast<std::size_t>(w) * h, 0);
    frame.normalAtCentre.assign(static_cast<std::size_t>(w) * h, glm::vec3(0.0f));
    const bool spotLights = std::any_of(scene.lights.begin(), scene.lights.end(),
                                        [](const Light& light) { return std::holds_alternative<SpotLight>(light); });
    if (spotLights) frame.conesAtCentre.assign(static_cast<std::size_t>(w) * h, 0);
    const bool horizonLights = std::any_of(scene.lights.begin(), scene.lights.end(),
                                           [](const Light& light) { return !std::holds_alternative<AreaLight>(light); });
    if (horizonLights) {
        frame.litAtCentre.assign(static_cast<std::size_t>(w) * h, 0);
        frame.horizonStepAtCentre.assign(static_cast<std::size_t>(w) * h, 0);
    }

    auto trace = [&](double px, double py) {
        const Ray ray = camera.ray(2.0 * px / w - 1.0, 1.0 - 2.0 * py / h);
        double tMin, tMax;
        camera.clip(ray, tMin, tMax);
        return geometry.intersect(ray, tMin, tMax);
    };
    // Clamped per sample, as a multisampled framebuffer stores them.
    auto sample = [&](const std::optional<Hit>& hit) {
        return hit ? glm::clamp(shade(scene, camera, *hit), 0.0, 1.0) : glm::clamp(scene.image.background, 0.0, 1.0);
    };
    std::atomic<bool> stopped{false};
    auto renderPixel = [&](int x, int row) {
        // Pixel (x, row) is centred on (x + ½, row + ½).
        const auto centre = trace(x + 0.5, row + 0.5);
        frame.objectAtCentre[static_cast<std::size_t>(row) * w + x] = centre ? centre->object : -1;
        if (centre) frame.normalAtCentre[static_cast<std::size_t>(row) * w + x] = glm::vec3(centre->geometricNormal);
        if (centre) frame.partAtCentre[static_cast<std::size_t>(row) * w + x] = partAt(scene, *centre);
        if (centre && spotLights) frame.conesAtCentre[static_cast<std::size_t>(row) * w + x] = conesHolding(scene, centre->position);
        if (centre && horizonLights) {
            const std::size_t at = static_cast<std::size_t>(row) * w + x;
            horizonsAt(scene, camera, *centre, frame.litAtCentre[at], frame.horizonStepAtCentre[at]);
        }
        glm::dvec3 I;
        if (n == 1) {
            I = sample(centre);
        } else {
            glm::dvec3 sum(0.0);
            for (int sy = 0; sy < n; ++sy) {
                for (int sx = 0; sx < n; ++sx) sum += sample(trace(x + (sx + 0.5) / n, row + (sy + 0.5) / n));
                // A pixel of 16×16 rays under area lights can be seconds where
                // the lights' integrals refine deeply: check per row of rays too.
                if (control.stopRequested()) {
                    stopped = true;
                    return;
                }
            }
            I = sum / double(n * n);
        }
        float* pixel = &frame.image.floats[(static_cast<std::size_t>(h - 1 - row) * w + x) * 4];
        pixel[0] = float(I.r);
        pixel[1] = float(I.g);
        pixel[2] = float(I.b);
    };
    // Square tiles, handed out in turn: the piece of work between two checks
    // of the control. Sized from the estimate to about kChunkMs of one core
    // (16×16 pixels at 1 ray a pixel; one pixel at 16×16 rays under area
    // lights, where a row of a 4096-pixel image was minutes).
    auto renderTile = [&](int x0, int y0) {
        for (int row = y0; row < std::min(y0 + tile, h); ++row) {
            for (int x = x0; x < std::min(x0 + tile, w) && !stopped; ++x) renderPixel(x, row);
        }
    };

    const int tilesAcross = (w + tile - 1) / tile, tiles = tilesAcross * ((h + tile - 1) / tile);
    std::atomic<int> nextTile{0};
    auto work = [&] {
        for (int next = nextTile++; next < tiles; next = nextTile++) {
            if (stopped || control.stopRequested()) {
                stopped = true;
                return;
            }
            renderTile(next % tilesAcross * tile, next / tilesAcross * tile);
            control.chunkDone();
        }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < workers; ++i) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (stopped) control.throwIfStopped("the reference render");
    // The ring of centres just outside the frame, for the silhouettes there.
    const std::size_t ring = 2 * (static_cast<std::size_t>(w) + 2) + 2 * static_cast<std::size_t>(h);
    frame.objectBeyondFrame.assign(ring, -1);
    frame.partBeyondFrame.assign(ring, 0);
    frame.normalBeyondFrame.assign(ring, glm::vec3(0.0f));
    for (int row = -1; row <= h; ++row) {
        for (int x = -1; x <= w; ++x) {
            const long at = frame.ringIndex(x, row);
            if (at < 0) continue;
            const auto centre = trace(x + 0.5, row + 0.5);
            if (!centre) continue;
            frame.objectBeyondFrame[std::size_t(at)] = centre->object;
            frame.partBeyondFrame[std::size_t(at)] = partAt(scene, *centre);
            frame.normalBeyondFrame[std::size_t(at)] = glm::vec3(centre->geometricNormal);
        }
    }
    frame.renderMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return frame;
}

}  // namespace phongd
