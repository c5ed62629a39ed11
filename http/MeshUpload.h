#pragma once
// PUT /v1/meshes: a mesh uploaded once and kept in the service's MeshStore
// (api/MeshStore.h), so that later scenes name it by id instead of sending it
// again (docs/scene-format.md, "Uploaded meshes"). The body is one of:
//   model/gltf-binary          a .glb
//   model/gltf+json            a .gltf whose buffers and images are data: URIs
//   model/obj (or text/plain)  an OBJ (no mtllib: send a file set for that)
//   application/json           {"positions": […], "normals": […], "indices": […]},
//                              the fields of an inline mesh
//   multipart/form-data        a file set: one .gltf, .glb or .obj part and
//                              the files it names, each part named by its name
// and it is read exactly as a scene's mesh of that kind is, with the same
// limits and problems. Its id is "sha256:" and the SHA-256 of the body; for a
// file set, of the lines `sha256sum` prints for its parts ("<hex>  <name>\n"),
// in the byte order of their names.
#include "MeshStore.h"
#include "Problem.h"

#include <httplib.h>

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>

namespace phongd {

struct MeshUploadAnswer {
    std::optional<Problem> problem;  // set: the upload was refused, nothing was stored
    int status = 201;                // 201: stored now; 200: the store held it already
    std::string body;                // application/json: the id and what the mesh holds
};

// Reads, checks and stores the request's mesh. `limits`: the service's; a file
// set is bounded by maxBodyBytes. The reading stops at `deadline` (a 504) and
// when the client goes away (a 503).
MeshUploadAnswer uploadMesh(const httplib::Request& req, MeshStore& store, const Limits& limits,
                            std::size_t maxBodyBytes, std::chrono::steady_clock::time_point deadline);

}  // namespace phongd
