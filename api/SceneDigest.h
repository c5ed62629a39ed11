#pragma once
// A digest of a scene document that two documents share exactly when they
// say the same: what the service's ETag and image cache are keyed by.
#include "CellDigest.h"
#include "CompactJson.h"
#include "Scene.h"

#include <string>
#include <string_view>
#include <vector>

namespace phongd {

// The digest of each packed array's cells (CellDigest.h), in document order:
// what the scene's digest and its inline meshes' digests are made of, hashed
// once (by the read-ahead, as it read them, where it did).
std::vector<Sha256Bytes> packedDigests(const CompactDocument& document);

// SHA-256, as 64 hex digits, of the document in a canonical form: members in
// key order, no white space, each number as parsed (each long number array
// as its kind, length and the digest of its packed cells), followed by
// `context` (what else decides the pixels: the build, the GL renderer). Two
// spellings of one scene (white space, member order) share a digest; 1 and
// 1.0 do not, and need not: a digest that differs costs a render, never a
// wrong image. `packed` is packedDigests(document).
std::string sceneDigest(const CompactDocument& document, const std::vector<Sha256Bytes>& packed,
                        std::string_view context);
std::string sceneDigest(const CompactDocument& document, std::string_view context);

// SHA-256 of bytes, as 64 hex digits.
std::string sha256Hex(std::string_view bytes);

// SHA-256, as 64 hex digits, of a mesh's content: its positions, normals,
// indices and texture coordinates, each as its length and the digest of its
// cells (CellDigest.h). Two meshes share it exactly when they draw the same triangles: what
// the GL renderer's mesh cache is keyed by, so a mesh sent again is not
// prepared and uploaded again.
std::string meshDigest(const TriangleMesh& mesh);
// The same digest, where an array's bytes are those of one of the document's
// packed arrays (an inline mesh's, read from them): its digest is taken from
// `packed` (packedDigests(document)) once the bytes compare equal, instead of
// hashing them a second time.
std::string meshDigest(const TriangleMesh& mesh, const CompactDocument& document,
                       const std::vector<Sha256Bytes>& packed);

}  // namespace phongd
