#pragma once
// Scene JSON (docs/design.md §3) → Scene. Parses first, then validates every field,
// collecting all problems (up to Limits::maxErrors) instead of stopping at one.
#include "FileSet.h"
#include "Limits.h"
#include "Problems.h"
#include "Scene.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongd {

// The text is not JSON (or nests deeper than Limits::maxJsonDepth).
struct SyntaxError {
    std::string message;
    std::size_t byte = 0;  // 0-based offset of the offending byte
    std::size_t line = 1;  // 1-based
    std::size_t column = 1;  // 1-based, in bytes
};

struct ParseResult {
    std::optional<Scene> scene;         // set exactly when the scene is valid
    std::optional<SyntaxError> syntax;  // malformed JSON
    std::vector<FieldProblem> problems; // valid JSON, invalid scene
    bool problemsTruncated = false;
    std::string digest;  // a valid scene's sceneDigest(document, digestContext) (SceneDigest.h)

    bool ok() const { return scene.has_value(); }
};

// digestContext: what beside the document decides the pixels (the service's
// build and GL renderer); empty: no digest is computed.
ParseResult parseScene(std::string_view text, const Limits& limits, std::string_view digestContext = {});

// A scene that comes with named files (FileSet.h): a mesh's "file" and every
// file it refers to are read from `files`. The digest covers the bytes of
// every file read, so a changed file is a changed scene.
ParseResult parseScene(std::string_view text, const Limits& limits, std::string_view digestContext,
                       const FileSet& files);

// "flat", "phong", … as they are written in the JSON.
const char* toString(ShadingMethod method);

}  // namespace phongd
