#pragma once
// Limits on what one scene may ask for. Every subcommand sets them from the
// flags that LimitTable.h describes (a new member gets a row there); the
// parser and the renderer enforce them, each where the quantity is known.
#include <cstddef>

namespace phongd {

struct Limits {
    int maxWidth = 4096;
    int maxHeight = 4096;
    long long maxPixels = 16'777'216;  // 16.8 MP, width × height
    int maxObjects = 256;
    long long maxTriangles = 4'000'000;  // after tessellation, over the whole scene
    long long maxMeshVertices = 1'000'000;  // per inline mesh
    // A texture file (api/TextureDecoding.h): its bytes, and its pixels, read
    // from its header before it is decoded; decoded, a pixel costs 12 bytes.
    std::size_t maxTextureBytes = std::size_t(32) << 20;  // 32 MiB
    long long maxTexturePixels = 4'194'304;               // 2048 × 2048
    long long maxTexturePixelsTotal = 16'777'216;         // over one mesh file's textures
    int maxLights = 16;                     // the shaders' MAX_LIGHTS
    int maxSamples = 8;                     // MSAA
    int maxAreaLightSamples = 256;          // points of one area light on the GL path
    int maxAreaSamplesTotal = 1024;         // over all area lights: the shaders' MAX_AREA_SAMPLES
    int maxTessellationLevel = 512;
    int maxReferenceSamples = 16;  // per axis: 256 rays per pixel
    int maxJsonDepth = 64;
    std::size_t maxErrors = 50;  // validation problems reported per scene
    // A scene's file set (api/FileSet.h): the files, each file's bytes, all of them.
    int maxFiles = 64;
    std::size_t maxFileBytes = std::size_t(64) << 20;      // 64 MiB
    std::size_t maxFileSetBytes = std::size_t(128) << 20;  // 128 MiB, the request body's default limit
};

}  // namespace phongd
