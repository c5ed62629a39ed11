#include "FolderFileSet.h"

#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>

namespace phongd {

namespace {

// The canonical path (every symbolic link followed), or "" where there is none.
std::string canonical(const std::string& path) {
    std::unique_ptr<char, decltype(&std::free)> resolved(realpath(path.c_str(), nullptr), &std::free);
    return resolved ? std::string(resolved.get()) : std::string();
}

}  // namespace

FolderFileSet::FolderFileSet(const std::string& folder, const Limits& limits)
    : m_root(canonical(folder.empty() ? "." : folder)), m_limits(limits) {}

const std::string* FolderFileSet::find(std::string_view name, std::string& problem) const {
    if (const auto it = m_read.find(name); it != m_read.end()) return &it->second;
    if (m_root.empty() || fileNameProblem(name)) return nullptr;
    const std::string inside = m_root == "/" ? m_root : m_root + "/";
    const std::string path = inside + std::string(name);
    const std::string resolved = canonical(path);
    if (resolved.empty()) return nullptr;  // no such file
    // Every link followed, the file must still lie inside the scene's folder.
    if (resolved.compare(0, inside.size(), inside) != 0) {
        problem = "it leads out of the scene's folder (through a symbolic link)";
        return nullptr;
    }
    struct stat status {};
    if (stat(resolved.c_str(), &status) != 0 || !S_ISREG(status.st_mode)) {
        problem = "it is not a regular file";
        return nullptr;
    }
    const auto size = static_cast<std::size_t>(status.st_size);
    if (size > m_limits.maxFileBytes) {
        problem = "it has " + std::to_string(size) + " bytes: a file may have at most " +
                  std::to_string(m_limits.maxFileBytes);
        return nullptr;
    }
    if (size > m_limits.maxFileSetBytes - m_totalBytes) {
        problem = "it takes the scene's files past " + std::to_string(m_limits.maxFileSetBytes) + " bytes in all";
        return nullptr;
    }
    std::ifstream file(resolved, std::ios::binary);
    if (!file) {
        problem = "it cannot be read";
        return nullptr;
    }
    std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (bytes.size() > m_limits.maxFileBytes || bytes.size() > m_limits.maxFileSetBytes - m_totalBytes) {
        problem = "it grew past the limits while it was read";
        return nullptr;
    }
    m_totalBytes += bytes.size();
    return &m_read.emplace(std::string(name), std::move(bytes)).first->second;
}

}  // namespace phongd
