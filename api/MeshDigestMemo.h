#pragma once
// The content digests (SceneDigest.h, meshDigest) of meshes read from a
// scene's files, kept by what each was read from. A file sent again with a
// scene (a file set's part, with every request) is then hashed once: its
// bytes for the scene's digest, as always, and not its arrays a second time
// for its content digest, which the GL renderer's mesh cache and the
// planner's mesh facts are keyed by.
//
// The key is the SHA-256 of all a file's mesh is read from: the file's name,
// the name and SHA-256 of every file its reading looked up, in order, and the
// limits. Reading is deterministic, so the digest a key maps to is the one
// meshDigest gives the mesh's arrays, computed when the key was first seen:
// a mesh keeps its digest, and the same triangles in another form share it.
// Bounded (kMeshDigestMemoEntries, the least recently used leave first);
// thread-safe.
#include <cstddef>
#include <optional>
#include <string>

namespace phongd {

constexpr std::size_t kMeshDigestMemoEntries = 256;

// The content digest kept for `key` (64 hex digits), if any; it becomes the most recently used.
std::optional<std::string> rememberedMeshDigest(const std::string& key);
void rememberMeshDigest(const std::string& key, const std::string& contentDigest);

}  // namespace phongd
