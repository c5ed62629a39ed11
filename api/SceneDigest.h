#pragma once
// A digest of a scene document that two documents share exactly when they
// say the same: what the service's ETag and image cache are keyed by.
#include "CompactJson.h"
#include "Scene.h"

#include <string>
#include <string_view>

namespace phongd {

// SHA-256, as 64 hex digits, of the document in a canonical form: members in
// key order, no white space, each number as parsed (the long number arrays as
// their packed cells), followed by `context` (what else decides the pixels:
// the build, the GL renderer). Two spellings of one scene (white space, member
// order) share a digest; 1 and 1.0 do not, and need not: a digest that differs
// costs a render, never a wrong image.
std::string sceneDigest(const CompactDocument& document, std::string_view context);

// SHA-256 of bytes, as 64 hex digits.
std::string sha256Hex(std::string_view bytes);

// SHA-256, as 64 hex digits, of an inline mesh's content: its positions,
// normals and indices, each with its length. Two meshes share it exactly when
// they draw the same triangles: what the GL renderer's mesh cache is keyed by,
// so a mesh sent again is not prepared and uploaded again.
std::string meshDigest(const TriangleMesh& mesh);

}  // namespace phongd
