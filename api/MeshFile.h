#pragma once
// What a mesh file (a glTF asset, an OBJ document) gives a scene object: one
// triangle mesh in the object's own frame, and the material the file gives it.
#include "Scene.h"

#include <optional>
#include <string>

namespace phongd {

struct MeshFileProblem {
    std::string field;   // the object's field at fault: "gltf", "obj" or "mtl"
    std::string detail;  // plain words, naming the place in the file
    std::string missingFile;  // set: the file set has no file of this name, which the file refers to
};

struct LoadedMesh {
    TriangleMesh mesh;
    // The file's material over phongd's defaults (docs/scene-format.md says
    // which of the file's fields map to which of the model's); nullopt where
    // the file gives none. The scene's own "material" fields override it.
    std::optional<Material> material;
    std::optional<MeshFileProblem> problem;  // set: the file was refused, mesh is empty

    bool ok() const { return !problem.has_value(); }
};

}  // namespace phongd
