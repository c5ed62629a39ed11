#pragma once
// A folder of test scenes, each NAME.json with its bounds beside it in
// NAME.bounds (JSON): the scenes are found by listing the folder when the test
// binary starts, so adding a scene and its bounds adds a test, without a list
// to edit or a rebuild. A scene without its bounds file is still a test, one
// that fails saying which file is missing; so is a bounds file without its scene.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace phongd::test {

// The names (file stems) of the folder's scenes and of its orphaned bounds
// files, sorted: both are parameters of the catalogue's tests, so that neither
// kind of file can be left out silently.
inline std::vector<std::string> catalogueNames(const std::string& directory) {
    std::vector<std::string> names;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
        const std::filesystem::path& path = entry.path();
        if (path.extension() == ".json" || path.extension() == ".bounds") names.push_back(path.stem().string());
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    // An empty folder (or a wrong path) gives one name that the test then
    // reports missing, rather than an instantiation with no tests at all.
    if (names.empty()) names.push_back("no_scene_in_" + std::filesystem::path(directory).filename().string());
    return names;
}

// A test's name holds letters, digits and underscores only.
inline std::string testNameFor(std::string name) {
    for (char& c : name) {
        const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
        if (!plain) c = '_';
    }
    return name;
}

inline std::string readWholeFile(const std::string& path) {
    std::ifstream file(path);
    return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

// NAME.json and NAME.bounds from the folder, both required: ok is false (and
// the test has failed, naming the file) when either is missing or the bounds
// are not JSON.
struct CatalogueEntry {
    bool ok = false;
    std::string scene;      // the scene file's text
    nlohmann::json bounds;  // the bounds file, parsed
};

inline CatalogueEntry readCatalogueEntry(const std::string& directory, const std::string& name) {
    CatalogueEntry entry;
    const std::string scenePath = directory + "/" + name + ".json";
    const std::string boundsPath = directory + "/" + name + ".bounds";
    if (!std::filesystem::exists(scenePath)) {
        ADD_FAILURE() << scenePath << " is missing: " << boundsPath << " bounds no scene";
        return entry;
    }
    if (!std::filesystem::exists(boundsPath)) {
        ADD_FAILURE() << scenePath << " has no bounds: write them to " << boundsPath
                      << " (the test's comment says what they hold)";
        return entry;
    }
    entry.scene = readWholeFile(scenePath);
    entry.bounds = nlohmann::json::parse(readWholeFile(boundsPath), nullptr, /*allow_exceptions=*/false);
    if (entry.bounds.is_discarded() || !entry.bounds.is_object()) {
        ADD_FAILURE() << boundsPath << " is not a JSON object";
        return entry;
    }
    entry.ok = true;
    return entry;
}

// A number the bounds must hold, at a JSON Pointer ("/phong/max"); fails the
// test naming the file and the pointer when it is absent or not a number.
inline double boundAt(const nlohmann::json& bounds, const std::string& pointer, const std::string& file) {
    const nlohmann::json::json_pointer at(pointer);
    if (!bounds.contains(at) || !bounds.at(at).is_number()) {
        ADD_FAILURE() << file << " has no number at " << pointer;
        return 0.0;
    }
    return bounds.at(at).get<double>();
}

}  // namespace phongd::test
