#pragma once
// What the command-line subcommands share: reading a scene, reporting its
// problems, writing a file whole or not at all.
#include "SceneParser.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace phongd {

// How a scene's problems name it: its path, or <stdin> for "-".
std::string sceneName(const std::string& path);

// Reads and parses the scene at path ("-": standard input), a mesh's "file"
// from the scene's folder (FolderFileSet.h). On failure prints
// the problems (SCENE: /pointer: detail, or SCENE:LINE:COLUMN: message for
// malformed JSON, or "cannot read SCENE: REASON") on stderr and returns
// nullopt; exitCode is then kExitNoInput or kExitInvalidScene (ExitCodes.h).
std::optional<Scene> loadScene(const std::string& path, const Limits& limits, int& exitCode);

// Writes bytes to path ("-": standard output) through a temporary file and a
// rename, so a failure leaves no partial file. On failure why (where given)
// gets the system's reason ("Permission denied", "Is a directory").
bool writeOutput(const std::string& path, const std::vector<std::uint8_t>& bytes, std::string* why = nullptr);

// Runs body and turns what it throws into a line on stderr and an exit
// status: kExitInvalidScene for a scene over a renderer limit (SCENE:
// /pointer: detail), kExitFailure for any other failure of `what` ("render").
int runReportingFailures(const std::string& scenePath, const char* what, const std::function<int()>& body);

}  // namespace phongd
