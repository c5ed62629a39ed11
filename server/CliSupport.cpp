#include "CliSupport.h"

#include "ExitCodes.h"
#include "FolderFileSet.h"
#include "RenderError.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>

namespace phongd {

std::string sceneName(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::optional<Scene> loadScene(const std::string& path, const Limits& limits, int& exitCode) {
    std::string text;
    if (path == "-") {
        text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    } else {
        std::ifstream file(path, std::ios::binary);
        if (!file) {
            std::cerr << "phongd: cannot read " << path << "\n";
            exitCode = kExitNoInput;
            return std::nullopt;
        }
        text.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    }
    // A mesh's "file" is read from the scene's folder (the current one for standard input).
    const std::size_t slash = path.rfind('/');
    const FolderFileSet files(path == "-" ? "." : slash == std::string::npos ? "." : path.substr(0, slash + 1), limits);
    ParseResult parsed = parseScene(text, limits, {}, files);
    if (parsed.syntax) {
        std::cerr << sceneName(path) << ":" << parsed.syntax->line << ":" << parsed.syntax->column << ": "
                  << parsed.syntax->message << "\n";
        exitCode = kExitInvalidScene;
        return std::nullopt;
    }
    if (!parsed.ok()) {
        for (const FieldProblem& problem : parsed.problems) {
            std::cerr << sceneName(path) << ": " << (problem.pointer.empty() ? "/" : problem.pointer) << ": "
                      << problem.detail << "\n";
        }
        if (parsed.problemsTruncated) std::cerr << sceneName(path) << ": (more problems not shown)\n";
        exitCode = kExitInvalidScene;
        return std::nullopt;
    }
    exitCode = 0;
    return std::move(parsed.scene);
}

bool writeOutput(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    if (path == "-") {
        std::cout.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        return bool(std::cout.flush());
    }
    const std::string partial = path + ".partial";
    {
        std::ofstream file(partial, std::ios::binary | std::ios::trunc);
        if (!file) return false;
        file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!file.flush()) {
            std::remove(partial.c_str());
            return false;
        }
    }
    return std::rename(partial.c_str(), path.c_str()) == 0;
}

int runReportingFailures(const std::string& scenePath, const char* what, const std::function<int()>& body) {
    try {
        return body();
    } catch (const RenderError& error) {
        if (error.kind() == RenderError::Kind::Scene) {
            std::cerr << sceneName(scenePath) << ": " << error.pointer() << ": " << error.what() << "\n";
            return kExitInvalidScene;
        }
        std::cerr << "phongd: " << what << " failed: " << error.what() << "\n";
    } catch (const std::exception& error) {
        std::cerr << "phongd: " << what << " failed: " << error.what() << "\n";
    }
    return kExitFailure;
}

}  // namespace phongd
