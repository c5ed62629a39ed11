#pragma once
// `phongd render SCENE.json -o OUT.png`: one scene, one image, no server.
#include "context/GLContext.h"

#include <string>

namespace phongd {

struct RenderCommandOptions {
    std::string scenePath;   // "-" reads standard input
    std::string outputPath;  // "-" writes standard output
    ContextOptions context;
    bool verbose = false;
};

// Returns the process exit status: 0 written, 2 invalid scene (problems on
// stderr), 1 any other failure.
int runRenderCommand(const RenderCommandOptions& options);

}  // namespace phongd
