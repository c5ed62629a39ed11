#include "CliSupport.h"

#include "ExitCodes.h"
#include "FolderFileSet.h"
#include "RenderError.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>

namespace phongd {

std::string sceneName(const std::string& path) { return path == "-" ? "<stdin>" : path; }

namespace {

// Everything on fd, or false with errno set. Plain read(2), not an istream: a
// stream's read error (a directory opened for reading) is an exception or a
// silent end, never the errno a user needs to see.
bool readAll(int fd, std::string& text) {
    char buffer[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n == 0) return true;
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        text.append(buffer, static_cast<std::size_t>(n));
    }
}

// The whole file at path ("-": standard input), or nullopt with why (the
// system's words for errno: "No such file or directory", "Is a directory").
std::optional<std::string> readSceneText(const std::string& path, std::string& why) {
    std::string text;
    if (path == "-") {
        if (readAll(STDIN_FILENO, text)) return text;
        why = std::strerror(errno);
        return std::nullopt;
    }
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        why = std::strerror(errno);
        return std::nullopt;
    }
    struct stat status {};
    bool ok = ::fstat(fd, &status) == 0;
    if (ok && S_ISDIR(status.st_mode)) {
        errno = EISDIR;  // Linux lets a directory be opened for reading; its read is what fails
        ok = false;
    }
    ok = ok && readAll(fd, text);
    if (!ok) why = std::strerror(errno);
    ::close(fd);
    return ok ? std::optional<std::string>(std::move(text)) : std::nullopt;
}

}  // namespace

std::optional<Scene> loadScene(const std::string& path, const Limits& limits, int& exitCode) {
    std::string why;
    const std::optional<std::string> read = readSceneText(path, why);
    if (!read) {
        std::cerr << "phongd: cannot read " << sceneName(path) << ": " << why << "\n";
        exitCode = kExitNoInput;
        return std::nullopt;
    }
    const std::string& text = *read;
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

bool writeOutput(const std::string& path, const std::vector<std::uint8_t>& bytes, std::string* why) {
    // errno is read at once, before a clean-up can change it.
    const auto fail = [why] {
        if (why) *why = std::strerror(errno);
        return false;
    };
    if (path == "-") {
        std::cout.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        return std::cout.flush() ? true : fail();
    }
    const std::string partial = path + ".partial";
    {
        std::ofstream file(partial, std::ios::binary | std::ios::trunc);
        if (!file) return fail();
        file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        if (!file.flush()) {
            fail();
            std::remove(partial.c_str());
            return false;
        }
    }
    if (std::rename(partial.c_str(), path.c_str()) != 0) {
        fail();  // a directory at path, say: the partial file must not stay behind
        std::remove(partial.c_str());
        return false;
    }
    return true;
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
