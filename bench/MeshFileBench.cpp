// Parse and render of one large mesh, carried as inline JSON numbers (the
// baseline), as a base64 .glb, as a base64 .gltf (its buffer a data: URI) and
// as OBJ text: median of --repeats frames of each, after one warm frame, and
// each form's ratio to the inline baseline, measured in the same run.
//   build/bench/phongd_mesh_file_bench [--repeats 7] [--stacks 158] [--backend egl|osmesa]
// The mesh is a UV sphere with its normals, --stacks × 2·stacks quads (158:
// 99,856 triangles, 50,403 vertices), drawn with Phong shading at 512×512.
#include "FrameMemory.h"
#include "GLRenderer.h"
#include "MeshFileWriters.h"
#include "SceneParser.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace phongd;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string sceneWith(const std::string& meshFields) {
    return R"({"image": {"width": 512, "height": 512},
        "camera": {"position": [1.2, 1.5, 3.0]},
        "lights": [{"type": "point", "position": [2, 3, 2]}],
        "objects": [{"type": "mesh", )" + meshFields + R"(, "material": {"color": [0.8, 0.5, 0.3]}}],
        "render": {"shading": "phong"}})";
}

struct Form {
    const char* name;
    std::string scene;
};

}  // namespace

int main(int argc, char** argv) {
    retainFreedFrameMemory();
    int repeats = 7;
    int stacks = 158;
    ContextOptions context;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--stacks") && i + 1 < argc) stacks = std::max(2, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--backend") && i + 1 < argc) {
            const std::string name = argv[++i];
            context.backend = name == "osmesa" ? Backend::OsMesa : Backend::Egl;
        }
    }
    const test::MeshGeometry sphere = test::uvSphere(stacks);
    const tinygltf::Model model = test::gltfModel(sphere);
    const std::vector<Form> forms = {
        {"inline JSON (baseline)", sceneWith("\"positions\": [" + test::jsonNumbers(sphere.positions) + "], \"normals\": [" +
                                             test::jsonNumbers(sphere.normals) + "], \"indices\": [" + test::jsonNumbers(sphere.indices) + "]")},
        {"glTF binary (.glb, base64)", sceneWith("\"gltf\": \"" + encodeBase64(test::glbOf(model)) + "\"")},
        {"glTF (.gltf, data: URI, base64)", sceneWith("\"gltf\": \"" + encodeBase64(test::gltfTextOf(model)) + "\"")},
        {"OBJ text", sceneWith("\"obj\": " + test::jsonString(test::objOf(sphere)))},
    };

    const Limits limits;
    GLRenderer renderer(context, limits, GLRendererOptions::oneFrame());
    std::printf("%zu triangles, %zu vertices, 512x512 Phong, %s, median of %d\n\n", sphere.indices.size() / 3,
                sphere.positions.size() / 3, toString(context.backend), repeats);
    std::printf("| form | scene bytes | parse | render | parse + render | ÷ inline |\n|---|---|---|---|---|---|\n");
    double baseline = 0.0;
    for (const Form& form : forms) {
        std::vector<double> parse, render, total;
        for (int r = 0; r <= repeats; ++r) {  // r = 0: the warm frame, not counted
            const Clock::time_point start = Clock::now();
            const ParseResult parsed = parseScene(form.scene, limits);
            const double parseMs = msSince(start);
            if (!parsed.ok()) {
                std::fprintf(stderr, "%s: the scene does not parse\n", form.name);
                return 1;
            }
            const Clock::time_point drawn = Clock::now();
            const Image image = renderer.render(*parsed.scene);
            const double renderMs = msSince(drawn);
            if (image.bytes.empty()) return 1;
            if (r == 0) continue;
            parse.push_back(parseMs);
            render.push_back(renderMs);
            total.push_back(parseMs + renderMs);
        }
        const double t = median(total);
        if (baseline == 0.0) baseline = t;
        std::printf("| %s | %zu | %.1f ms | %.1f ms | %.1f ms | %.2f |\n", form.name, form.scene.size(), median(parse),
                    median(render), t, t / baseline);
    }
    return 0;
}
