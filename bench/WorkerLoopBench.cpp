// The bare loop a render service cannot beat: N threads, each with its own
// GLRenderer (as a render worker has), rendering and PNG-encoding the textbook
// sphere back to back, no HTTP. items_per_second is frames per second over
// all threads. LP_NUM_THREADS and PHONGD_BACKEND are read as phongd serve reads them.
//   build/bench/phongd_worker_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include "FrameMemory.h"
#include "GLRenderer.h"
#include "ImageEncoder.h"
#include "SceneParser.h"
#include "TextbookScene.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <thread>

namespace {

using namespace phongd;

void BM_WorkerLoop(benchmark::State& state) {
    // One renderer per benchmark thread, made on that thread, kept for the run
    // (never destroyed: Mesa's exit handlers run before thread_local cleanup).
    thread_local GLRenderer* renderer = nullptr;
    if (!renderer) {
        ContextOptions options;
        if (const char* name = std::getenv("PHONGD_BACKEND")) options.backend = parseBackend(name).value_or(Backend::Auto);
        renderer = new GLRenderer(options, Limits{});
    }
    const Scene scene = bench::loadTextbookScene();
    for (auto _ : state) {
        Image image = renderer->render(scene);
        EncodedImage png = encodeImage(image, scene.image);
        benchmark::DoNotOptimize(png.bytes.data());
    }
    state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_WorkerLoop)->Threads(1)->Threads(2)->UseRealTime()->MinTime(2.0)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    phongd::retainFreedFrameMemory();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
