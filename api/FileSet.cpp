#include "FileSet.h"

#include <vector>

namespace phongd {

namespace {

std::vector<std::string_view> segmentsOf(std::string_view path) {
    std::vector<std::string_view> segments;
    std::size_t at = 0;
    while (at <= path.size()) {
        std::size_t end = path.find('/', at);
        if (end == std::string_view::npos) end = path.size();
        segments.push_back(path.substr(at, end - at));
        at = end + 1;
    }
    return segments;
}

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace

std::optional<std::string> fileNameProblem(std::string_view name) {
    if (name.empty()) return "is empty";
    if (name.size() > kMaxFileNameBytes) return "is longer than " + std::to_string(kMaxFileNameBytes) + " bytes";
    if (name.front() == '/') return "is an absolute path: a file is named relative to the scene";
    for (char c : name) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f) return "has a control character";
        if (c == '\\') return "has a '\\': folders are separated by '/'";
        if (c == ':') return "has a ':': a file is named by a relative path, never by a URL or a drive";
    }
    for (std::string_view segment : segmentsOf(name)) {
        if (segment.empty()) return "has an empty folder name ('//' or a '/' at the end)";
        if (segment == "." || segment == "..") return "has a '.' or '..' folder: a name is a plain relative path";
    }
    return std::nullopt;
}

ResolvedName resolveReference(std::string_view from, std::string_view reference) {
    ResolvedName resolved;
    if (reference.empty()) {
        resolved.problem = "is empty";
        return resolved;
    }
    if (reference.front() == '/') {
        resolved.problem = "is an absolute path: phongd reads only the files sent with the scene";
        return resolved;
    }
    // A scheme ("file:", "http:") or a drive ("C:") before the first '/'.
    if (const std::size_t colon = reference.find(':');
        colon != std::string_view::npos && colon < reference.find('/')) {
        resolved.problem = "is a URL or a drive path: phongd reads only the files sent with the scene, by name";
        return resolved;
    }
    std::vector<std::string_view> path;
    if (const std::size_t slash = from.rfind('/'); slash != std::string_view::npos) {
        path = segmentsOf(from.substr(0, slash));
    }
    for (std::string_view segment : segmentsOf(reference)) {
        if (segment.empty() || segment == ".") continue;
        if (segment == "..") {
            if (path.empty()) {
                resolved.problem = "climbs out of the files sent with the scene ('..')";
                return resolved;
            }
            path.pop_back();
            continue;
        }
        path.push_back(segment);
    }
    for (std::string_view segment : path) {
        if (!resolved.name.empty()) resolved.name += '/';
        resolved.name += segment;
    }
    if (auto problem = fileNameProblem(resolved.name)) resolved.problem = "names \"" + resolved.name + "\", which " + *problem;
    return resolved;
}

ResolvedName resolveUriReference(std::string_view from, std::string_view uri) {
    std::string decoded;
    decoded.reserve(uri.size());
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%') {
            const int high = i + 2 < uri.size() ? hexValue(uri[i + 1]) : -1;
            const int low = i + 2 < uri.size() ? hexValue(uri[i + 2]) : -1;
            if (high < 0 || low < 0) {
                ResolvedName bad;
                bad.problem = "has a '%' that is not followed by two hex digits";
                return bad;
            }
            decoded += static_cast<char>(high * 16 + low);
            i += 2;
        } else {
            decoded += uri[i];
        }
    }
    return resolveReference(from, decoded);
}

std::optional<MemoryFileSet::Refusal> MemoryFileSet::refusal(const std::string& name, std::size_t bytes) const {
    if (auto problem = fileNameProblem(name)) return Refusal{"has a file name that " + *problem, false};
    if (m_files.count(name)) return Refusal{"is a second file of the name \"" + name + "\"", false};
    if (m_files.size() >= static_cast<std::size_t>(m_limits.maxFiles)) {
        return Refusal{"is one file too many: a scene may come with at most " + std::to_string(m_limits.maxFiles) +
                           " files",
                       false};
    }
    if (bytes > m_limits.maxFileBytes) {
        return Refusal{"has " + std::to_string(bytes) + " bytes: a file may have at most " +
                           std::to_string(m_limits.maxFileBytes),
                       true};
    }
    if (bytes > m_limits.maxFileSetBytes - m_totalBytes) {
        return Refusal{"takes the scene's files past " + std::to_string(m_limits.maxFileSetBytes) + " bytes in all",
                       true};
    }
    return std::nullopt;
}

std::optional<MemoryFileSet::Refusal> MemoryFileSet::add(std::string name, std::string bytes) {
    if (auto refused = refusal(name, bytes.size())) return refused;
    m_owned.push_back(std::move(bytes));
    m_totalBytes += m_owned.back().size();
    m_files.emplace(std::move(name), &m_owned.back());
    return std::nullopt;
}

std::optional<MemoryFileSet::Refusal> MemoryFileSet::addView(std::string name, const std::string& bytes) {
    if (auto refused = refusal(name, bytes.size())) return refused;
    m_totalBytes += bytes.size();
    m_files.emplace(std::move(name), &bytes);
    return std::nullopt;
}

const std::string* MemoryFileSet::find(std::string_view name, std::string&) const {
    const auto it = m_files.find(name);
    return it == m_files.end() ? nullptr : it->second;
}

}  // namespace phongd
