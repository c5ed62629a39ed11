#include "LimitTable.h"

#include <nlohmann/json.hpp>

#include <limits>

namespace phongd {

namespace {

constexpr long long kNoMaximum = std::numeric_limits<long long>::max();

LimitDescriptor limit(decltype(LimitDescriptor::member) member, std::string flag, std::string env, std::string help,
                      long long minimum, long long maximum, std::string name,
                      std::vector<std::string> schemaPaths = {}, bool changesImage = false) {
    LimitDescriptor d;
    d.member = member;
    d.flag = std::move(flag);
    d.env = std::move(env);
    d.help = std::move(help);
    d.minimum = minimum;
    d.maximum = maximum;
    d.name = std::move(name);
    d.inInfo = !d.flag.empty();
    d.schemaPaths = std::move(schemaPaths);
    d.changesImage = changesImage;
    return d;
}

}  // namespace

const std::vector<LimitDescriptor>& limitTable() {
    static const std::vector<LimitDescriptor> table = [] {
        std::vector<LimitDescriptor> t{
            limit(&Limits::maxJsonDepth, "--max-json-depth", "PHONGD_MAX_JSON_DEPTH", "deepest JSON nesting", 2, 10000,
                  "max_json_depth"),
            limit(&Limits::maxWidth, "--max-width", "PHONGD_MAX_WIDTH", "widest image", 1, 32768, "max_width",
                  {"/components/schemas/ImageOptions/properties/width/maximum"}),
            limit(&Limits::maxHeight, "--max-height", "PHONGD_MAX_HEIGHT", "tallest image", 1, 32768, "max_height",
                  {"/components/schemas/ImageOptions/properties/height/maximum"}),
            limit(&Limits::maxPixels, "--max-pixels", "PHONGD_MAX_PIXELS", "largest width × height", 1, kNoMaximum,
                  "max_pixels"),
            limit(&Limits::maxObjects, "--max-objects", "PHONGD_MAX_OBJECTS", "most objects in a scene", 0, kNoMaximum,
                  "max_objects", {"/components/schemas/Scene/properties/objects/maxItems"}),
            // The planner shares it among the visible objects: a lower one
            // plans coarser levels for the same scene.
            limit(&Limits::maxTriangles, "--max-triangles", "PHONGD_MAX_TRIANGLES", "most triangles after tessellation",
                  1, kNoMaximum, "max_triangles", {}, true),
            limit(&Limits::maxMeshVertices, "--max-mesh-vertices", "PHONGD_MAX_MESH_VERTICES",
                  "most vertices of one mesh", 0, kNoMaximum, "max_mesh_vertices"),
            limit(&Limits::maxFiles, "--max-files", "PHONGD_MAX_FILES", "most files sent with a multipart scene", 0, 4096,
                  "max_files"),
            limit(&Limits::maxFileBytes, "--max-file-bytes", "PHONGD_MAX_FILE_BYTES", "largest file sent with a scene", 0,
                  kNoMaximum, "max_file_bytes"),
            // 64: the light arrays of the general program must fit the
            // driver's uniform components (checked when a renderer starts).
            limit(&Limits::maxLights, "--max-lights", "PHONGD_MAX_LIGHTS", "most lights in a scene", 1, 64, "max_lights",
                  {"/components/schemas/Scene/properties/lights/maxItems"}),
            limit(&Limits::maxSamples, "--max-samples", "PHONGD_MAX_SAMPLES", "most MSAA samples per pixel", 1, 8,
                  "max_samples"),
            // No flags: the shaders' and the planner's own bounds.
            limit(&Limits::maxTessellationLevel, "", "", "", 1, kNoMaximum, "max_tessellation_level",
                  {"/components/schemas/Tessellation/anyOf/1/maximum"}, true),
            limit(&Limits::maxAreaLightSamples, "", "", "", 1, kNoMaximum, "max_area_light_samples",
                  {"/components/schemas/RectAreaLight/properties/samples/anyOf/1/maximum",
                   "/components/schemas/DiskAreaLight/properties/samples/anyOf/1/maximum"},
                  true),
            limit(&Limits::maxAreaSamplesTotal, "", "", "", 1, kNoMaximum, "max_area_samples_total", {}, true),
            limit(&Limits::maxReferenceSamples, "", "", "", 1, kNoMaximum, "max_reference_samples",
                  {"/components/schemas/RenderOptions/properties/reference_samples/maximum"}),
            limit(&Limits::maxTextureBytes, "", "", "", 0, kNoMaximum, "max_texture_bytes"),
            limit(&Limits::maxTexturePixels, "", "", "", 0, kNoMaximum, "max_texture_pixels"),
            limit(&Limits::maxTexturePixelsTotal, "", "", "", 0, kNoMaximum, "max_texture_pixels_total"),
            limit(&Limits::maxErrors, "", "", "", 1, kNoMaximum, "max_errors"),
            limit(&Limits::maxFileSetBytes, "", "", "", 0, kNoMaximum, "max_file_set_bytes"),
        };
        for (LimitDescriptor& d : t) {
            if (d.flag == "--max-samples") d.allowed = {1, 2, 4, 8};  // the counts a framebuffer may have
            if (d.name == "max_tessellation_level") d.inInfo = true;  // a scene's level is checked against it
        }
        return t;
    }();
    return table;
}

long long limitValue(const Limits& limits, const LimitDescriptor& limit) {
    return std::visit([&](auto member) { return static_cast<long long>(limits.*member); }, limit.member);
}

std::string limitsDigestContext(const Limits& limits) {
    std::string text = "limits";
    for (const LimitDescriptor& limit : limitTable()) {
        if (!limit.changesImage) continue;
        text += " " + limit.name + "=" + std::to_string(limitValue(limits, limit));
    }
    return text;
}

void applyLimitsToOpenApi(nlohmann::ordered_json& document, const Limits& limits) {
    for (const LimitDescriptor& limit : limitTable()) {
        for (const std::string& path : limit.schemaPaths) {
            // at() throws where the path is not in the document: a moved
            // schema must move its path here too.
            document.at(nlohmann::ordered_json::json_pointer(path)) = limitValue(limits, limit);
        }
    }
}

}  // namespace phongd
