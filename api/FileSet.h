#pragma once
// The named files that come with a scene: the parts of a multipart request, or
// the files beside a scene file on the command line. A mesh object names its
// file ("file": "engine.gltf"), and every reference inside that file (a glTF
// buffer or image uri, an OBJ's mtllib, an MTL's map_Kd) names another file of
// the same set, relative to the folder of the file that holds it. Names are
// looked up in the set, never on the server's file system.
//
// A name is a relative path: segments separated by '/', none empty, "." or
// "..", no '\', no control character, no ':' (so no "file:" or "C:"), at most
// kMaxFileNameBytes. A reference is resolved against its file's folder, then
// checked as a name: one that climbs out of the set ("../x", "/etc/passwd",
// "file:///x", "http://x") is refused, not looked up.
#include "Limits.h"

#include <cstddef>
#include <list>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace phongd {

constexpr std::size_t kMaxFileNameBytes = 255;

// Why `name` is not a file name of a set (plain words), or nullopt when it is one.
std::optional<std::string> fileNameProblem(std::string_view name);

// A reference written in file `from` (itself a name of the set), as a name of
// the set: `reference` is a path relative to from's folder. `problem` says why
// it cannot be one (it is absolute, has a scheme, or climbs above the set).
struct ResolvedName {
    std::string name;
    std::optional<std::string> problem;
};
ResolvedName resolveReference(std::string_view from, std::string_view reference);

// The same for a URI reference (a glTF "uri"): percent-decoded first
// (RFC 3986: "%20" is a space, "+" stays "+"), then resolved as above.
ResolvedName resolveUriReference(std::string_view from, std::string_view uri);

// Where a scene's named files come from. find may be called from one thread at
// a time; the bytes it returns live as long as the set.
class FileSet {
public:
    virtual ~FileSet() = default;

    // The bytes of the file called `name` (a valid name), or nullptr where the
    // set has none; `problem`, when set, says why (else: no such file).
    virtual const std::string* find(std::string_view name, std::string& problem) const = 0;
};

// No files at all: what a scene without a file set resolves against.
class EmptyFileSet final : public FileSet {
public:
    const std::string* find(std::string_view, std::string&) const override { return nullptr; }
};

// Files held in memory: a request's parts. add refuses a bad name, a second
// file of one name, and anything over the limits (Limits::maxFiles,
// maxFileBytes, maxFileSetBytes).
class MemoryFileSet final : public FileSet {
public:
    explicit MemoryFileSet(const Limits& limits) : m_limits(limits) {}

    struct Refusal {
        std::string detail;     // why, in plain words
        bool overSize = false;  // a byte limit (per file or per set), not a name or the count
    };
    // nullopt: added.
    std::optional<Refusal> add(std::string name, std::string bytes);
    // The same for bytes that stay the caller's (a request's body or part,
    // which outlives the set): not copied, a request's files being up to the
    // body limit.
    std::optional<Refusal> addView(std::string name, const std::string& bytes);

    const std::string* find(std::string_view name, std::string& problem) const override;

    std::size_t count() const { return m_files.size(); }
    std::size_t totalBytes() const { return m_totalBytes; }

private:
    std::optional<Refusal> refusal(const std::string& name, std::size_t bytes) const;

    Limits m_limits;
    std::map<std::string, const std::string*, std::less<>> m_files;
    std::list<std::string> m_owned;  // the bytes add() took; a list, so that they never move
    std::size_t m_totalBytes = 0;
};

}  // namespace phongd
