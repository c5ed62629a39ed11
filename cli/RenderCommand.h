#pragma once
// `phongd render SCENE.json -o OUT.png`: one scene, one image, no server.
#include "Limits.h"
#include "context/GLContext.h"

#include <string>

namespace phongd {

struct RenderCommandOptions {
    std::string scenePath;   // "-" reads standard input
    std::string outputPath;  // "-" writes standard output
    ContextOptions context;
    bool verbose = false;  // also the backend, the timings and the plan of each object
    Limits limits;  // the limit flags (LimitTable.h), as `phongd serve` takes them
};

// The format is the scene's /image/format, else the output's extension (.png,
// .exr); a disagreement between them is a usage error. Returns ExitCodes.h's
// status: 0 written, 2 invalid scene (problems on stderr), 64 the output's
// name, 66 unreadable, 70 render failed, 73 not written.
int runRenderCommand(const RenderCommandOptions& options);

}  // namespace phongd
