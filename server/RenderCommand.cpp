#include "RenderCommand.h"

#include "GLRenderer.h"
#include "ImageEncoder.h"
#include "RenderError.h"
#include "SceneParser.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

namespace phongd {

namespace {

bool readAll(const std::string& path, std::string& text) {
    if (path == "-") {
        text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
        return true;
    }
    std::ifstream file(path, std::ios::binary);
    if (!file) return false;
    text.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    return true;
}

bool writeAll(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    if (path == "-") {
        std::cout.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        return bool(std::cout.flush());
    }
    // Written beside the target and renamed, so a failure leaves no partial file.
    const std::string partial = path + ".partial";
    {
        std::ofstream file(partial, std::ios::binary | std::ios::trunc);
        if (!file) return false;
        file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!file.flush()) {
            std::remove(partial.c_str());
            return false;
        }
    }
    return std::rename(partial.c_str(), path.c_str()) == 0;
}

double millisecondsBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

int runRenderCommand(const RenderCommandOptions& options) {
    std::string text;
    if (!readAll(options.scenePath, text)) {
        std::cerr << "phongd: cannot read " << options.scenePath << "\n";
        return 1;
    }
    const Limits limits;
    const auto parseStart = std::chrono::steady_clock::now();
    ParseResult parsed = parseScene(text, limits);
    const auto parseEnd = std::chrono::steady_clock::now();
    if (parsed.syntax) {
        std::cerr << "phongd: " << options.scenePath << ":" << parsed.syntax->line << ":" << parsed.syntax->column
                  << ": " << parsed.syntax->message << "\n";
        return 2;
    }
    if (!parsed.ok()) {
        for (const FieldProblem& problem : parsed.problems) {
            std::cerr << "phongd: " << options.scenePath << ": " << (problem.pointer.empty() ? "/" : problem.pointer)
                      << ": " << problem.detail << "\n";
        }
        if (parsed.problemsTruncated) std::cerr << "phongd: (more problems not shown)\n";
        return 2;
    }

    try {
        GLRenderer renderer(options.context, limits);
        FrameTimings timings;
        const Image image = renderer.render(*parsed.scene, Readback::ForOutput, &timings);
        const auto encodeStart = std::chrono::steady_clock::now();
        const EncodedImage encoded = encodeImage(image, parsed.scene->image);
        const auto encodeEnd = std::chrono::steady_clock::now();
        if (!writeAll(options.outputPath, encoded.bytes)) {
            std::cerr << "phongd: cannot write " << options.outputPath << "\n";
            return 1;
        }
        if (options.verbose) {
            const GLInfo& info = renderer.info();
            std::cerr << "phongd: " << info.backend << ", " << info.renderer << " (" << info.version << ")\n"
                      << "phongd: parse " << millisecondsBetween(parseStart, parseEnd) << " ms, draw "
                      << timings.drawMs << " ms, readback " << timings.readbackMs << " ms, encode "
                      << millisecondsBetween(encodeStart, encodeEnd) << " ms, " << encoded.bytes.size()
                      << " bytes\n";
        }
        return 0;
    } catch (const RenderError& error) {
        if (error.kind() == RenderError::Kind::Scene) {
            std::cerr << "phongd: " << options.scenePath << ": " << error.pointer() << ": " << error.what() << "\n";
            return 2;
        }
        std::cerr << "phongd: render failed: " << error.what() << "\n";
    } catch (const std::exception& error) {
        std::cerr << "phongd: " << error.what() << "\n";
    }
    return 1;
}

}  // namespace phongd
