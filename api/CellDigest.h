#pragma once
// The digest of an array of 4-byte cells (a packed array's, a mesh's):
// SHA-256 over the SHA-256 of each block of kDigestBlockCells cells, in
// order, the last block the rest. A tree of one level rather than one
// stream, so that the threads that read an inline mesh's long arrays in
// pieces (FastArrays.h), a block each, hash each piece as they read it,
// while its cells are still in their caches, and the hashing is shared as
// evenly as the reading. Internal: keys of the caches (the scene's ETag, the
// GL mesh cache, the planner's mesh facts), never a mesh upload's id, which
// is the SHA-256 of the uploaded bytes (MeshStore.h).
#include <openssl/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace phongd {

// The SHA-256 of some bytes, raw.
using Sha256Bytes = std::array<unsigned char, 32>;

constexpr std::size_t kDigestBlockCells = 8192;  // 32 KiB of cells

// OpenSSL's SHA-256, fetched from its default provider once: EVP_sha256()
// fetches it again on every digest it starts (OpenSSL 3's implicit fetch, a
// lookup in its method store under a lock), which cost more than hashing a
// 32 KiB block of cells.
const EVP_MD* sha256Algorithm();

// SHA-256 of bytes (one block's cells, or the blocks' digests).
Sha256Bytes sha256Of(const void* bytes, std::size_t size);

// The digest of cells[0, count): the SHA-256 of its blocks' SHA-256s.
Sha256Bytes cellsDigest(const std::uint32_t* cells, std::size_t count);
// The same from its blocks' digests, already taken (blockDigests[k] =
// sha256Of the cells of block k).
Sha256Bytes cellsDigestOfBlocks(const std::vector<Sha256Bytes>& blockDigests);

}  // namespace phongd
