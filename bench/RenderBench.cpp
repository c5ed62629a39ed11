// The steady-state textbook frame (docs/design.md §5), per stage:
// draw, readback, encode; and the whole frame, on each backend. A plain libpng
// encoder (zlib level 1, Sub filter) runs beside it as the baseline the PNG
// stage is judged against, and BM_PngWriterSettings sweeps PngWriter's filter
// and libdeflate level on the same frame (the figures behind PngWriter.cpp's
// choice; its name keeps it out of --benchmark_filter=Encode).
#include "FrameMemory.h"
#include "GLRenderer.h"
#include "ImageEncoder.h"
#include "PngWriter.h"
#include "SceneParser.h"
#include "TextbookScene.h"

#include <benchmark/benchmark.h>
#include <png.h>

#include <map>
#include <memory>
#include <stdexcept>

namespace {

using namespace phongd;

const Scene& textbookScene() {
    static const Scene scene = bench::loadTextbookScene();
    return scene;
}

GLRenderer& renderer(Backend backend) {
    // Kept for the whole run, like a render worker's; never destroyed, since
    // Mesa's exit handlers run before static destructors.
    static std::map<Backend, GLRenderer*> renderers;
    GLRenderer*& slot = renderers[backend];
    if (!slot) {
        ContextOptions options;
        options.backend = backend;
        slot = new GLRenderer(options, Limits{});
    }
    return *slot;
}

Backend backendOf(const benchmark::State& state) {
    return state.range(0) == 0 ? Backend::Egl : Backend::OsMesa;
}

void setLabel(benchmark::State& state) { state.SetLabel(toString(backendOf(state))); }

// draw + readback, with each stage's own mean reported as a counter.
void BM_DrawReadback(benchmark::State& state) {
    GLRenderer& gl = renderer(backendOf(state));
    const Scene& scene = textbookScene();
    double drawMs = 0.0, readbackMs = 0.0;
    for (auto _ : state) {
        FrameTimings timings;
        Image image = gl.render(scene, Readback::ForOutput, &timings);
        benchmark::DoNotOptimize(image.bytes.data());
        drawMs += timings.drawMs;
        readbackMs += timings.readbackMs;
    }
    state.counters["draw_ms"] = drawMs / double(state.iterations());
    state.counters["readback_ms"] = readbackMs / double(state.iterations());
    setLabel(state);
}

// draw + readback + PNG encode: what one /v1/render costs past parsing.
void BM_Frame(benchmark::State& state) {
    GLRenderer& gl = renderer(backendOf(state));
    const Scene& scene = textbookScene();
    for (auto _ : state) {
        Image image = gl.render(scene);
        EncodedImage png = encodeImage(image, scene.image);
        benchmark::DoNotOptimize(png.bytes.data());
    }
    setLabel(state);
}

void BM_EncodePng(benchmark::State& state) {
    const Image image = renderer(Backend::OsMesa).render(textbookScene());
    std::size_t bytes = 0;
    for (auto _ : state) {
        EncodedImage png = encodeImage(image, textbookScene().image);
        bytes = png.bytes.size();
        benchmark::DoNotOptimize(png.bytes.data());
    }
    state.counters["png_bytes"] = double(bytes);
}

// Baseline: libpng by hand, zlib level 1, Sub filter, RGB rows from the RGBA frame.
void BM_EncodePngLibpngBaseline(benchmark::State& state) {
    const Image image = renderer(Backend::OsMesa).render(textbookScene());
    const int w = image.width, h = image.height;
    std::vector<png_byte> rgb(std::size_t(w) * h * 3);
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::vector<unsigned char> out;
        png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
        png_infop info = png_create_info_struct(png);
        png_set_write_fn(
            png, &out,
            [](png_structp p, png_bytep data, png_size_t length) {
                auto* sink = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(p));
                sink->insert(sink->end(), data, data + length);
            },
            nullptr);
        png_set_compression_level(png, 1);
        png_set_filter(png, 0, PNG_FILTER_SUB);
        png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_write_info(png, info);
        for (int row = 0; row < h; ++row) {
            // The same flip and alpha drop the real encoder does.
            const std::uint8_t* source = image.bytes.data() + std::size_t(h - 1 - row) * w * 4;
            png_bytep target = rgb.data() + std::size_t(row) * w * 3;
            for (int x = 0; x < w; ++x) {
                target[3 * x] = source[4 * x];
                target[3 * x + 1] = source[4 * x + 1];
                target[3 * x + 2] = source[4 * x + 2];
            }
            png_write_row(png, target);
        }
        png_write_end(png, nullptr);
        png_destroy_write_struct(&png, &info);
        bytes = out.size();
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["png_bytes"] = double(bytes);
}

// PngWriter alone on the textbook frame, with filter range(0) (PNG's filter
// type: 0 None, 1 Sub, 2 Up) and libdeflate level range(1).
void BM_PngWriterSettings(benchmark::State& state) {
    const Image image = renderer(Backend::OsMesa).render(textbookScene());
    PngSettings settings;
    settings.filter = static_cast<PngFilter>(state.range(0));
    settings.level = int(state.range(1));
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::vector<std::uint8_t> png = writePng(image.bytes.data(), image.width, image.height, settings);
        bytes = png.size();
        benchmark::DoNotOptimize(png.data());
    }
    state.counters["png_bytes"] = double(bytes);
}

}  // namespace

// The CPU column of the frame's benchmarks is the process's CPU time, llvmpipe's
// rasterizer threads included (as phongd_bare_loop_bench reports it).
BENCHMARK(BM_DrawReadback)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_Frame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_EncodePngLibpngBaseline)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_PngWriterSettings)
    ->ArgsProduct({{0, 1, 2}, {1, 2, 3, 4, 5, 6}})
    ->ArgNames({"filter", "level"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

int main(int argc, char** argv) {
    phongd::retainFreedFrameMemory();  // as phongd itself runs
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
