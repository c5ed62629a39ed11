// phongd: `render` one scene to a file, or `serve` scenes over HTTP.
#include "FrameMemory.h"
#include "RenderCommand.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <map>

int main(int argc, char** argv) {
    phongd::retainFreedFrameMemory();
    CLI::App app{"phongd: a headless shading service (Phong illumination, flat/Gouraud/Phong shading)"};
    app.require_subcommand(1);

    const std::map<std::string, phongd::Backend> backends{
        {"auto", phongd::Backend::Auto}, {"egl", phongd::Backend::Egl}, {"osmesa", phongd::Backend::OsMesa}};

    phongd::RenderCommandOptions render;
    int eglDevice = -1;
    CLI::App* renderCommand = app.add_subcommand("render", "render SCENE.json to an image file");
    renderCommand->add_option("scene", render.scenePath, "scene JSON file, or - for standard input")->required();
    renderCommand->add_option("-o,--output", render.outputPath, "image file to write, or - for standard output")
        ->required();
    renderCommand->add_option("--backend", render.context.backend, "auto (EGL, then OSMesa), egl or osmesa")
        ->transform(CLI::CheckedTransformer(backends, CLI::ignore_case))
        ->envname("PHONGD_BACKEND");
    renderCommand->add_option("--egl-device", eglDevice, "index of the EGL device to use (default: the first)")
        ->envname("PHONGD_EGL_DEVICE");
    renderCommand->add_flag("-v,--verbose", render.verbose, "print the backend and the stage timings");

    CLI11_PARSE(app, argc, argv);

    if (eglDevice >= 0) render.context.eglDevice = eglDevice;
    if (*renderCommand) return phongd::runRenderCommand(render);
    return EXIT_FAILURE;
}
