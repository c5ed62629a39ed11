#pragma once
// The files beside a scene file, for the command line: a name of the set
// (FileSet.h) is a path relative to the scene's folder. A name has no "..", no
// leading '/' and no scheme already; what is refused here is a symbolic link
// (of the file or of a folder on its way) that leads out of the folder, and
// anything that is not a regular file. The limits of a request's file set hold
// here too, and each file is read once.
#include "FileSet.h"
#include "Limits.h"

#include <map>
#include <string>

namespace phongd {

class FolderFileSet final : public FileSet {
public:
    // folder: the scene's folder ("" or "." for the current one).
    FolderFileSet(const std::string& folder, const Limits& limits);

    const std::string* find(std::string_view name, std::string& problem) const override;

private:
    std::string m_root;  // the folder's canonical path, without a trailing '/'; empty: it does not exist
    Limits m_limits;
    mutable std::map<std::string, std::string, std::less<>> m_read;
    mutable std::size_t m_totalBytes = 0;
};

}  // namespace phongd
