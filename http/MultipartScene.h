#pragma once
// A scene sent as multipart/form-data (POST /v1/render, /v1/compare): the part
// named "scene" is the scene's JSON; every other part is a file of its file
// set (api/FileSet.h), named by the part's name ("-F engine.gltf=@…"), which a
// mesh's "file" and the files inside it refer to.
#include "FileSet.h"
#include "Problem.h"

#include <httplib.h>

#include <optional>
#include <string>

namespace phongd {

// Fills `files` from the form's parts and points `sceneText` at the scene
// part's bytes (they live in `form`, and so do the files': `form` must
// outlive `files`). nullopt: done; else the problem to
// answer: 413 for a file over a size limit, 422 for a missing scene part, a
// bad or repeated name, or too many files.
std::optional<Problem> readMultipartScene(const httplib::MultipartFormData& form, MemoryFileSet& files,
                                          const std::string*& sceneText);

}  // namespace phongd
