#pragma once
// The real phongd binary run as a user's shell runs it: arguments, standard
// input from a file, standard output and error into files.
#include <sys/types.h>

#include <string>
#include <vector>

namespace phongd::test {

// Starts PHONGD_BINARY with arguments; stdinPath "" reads /dev/null.
pid_t startPhongd(const std::vector<std::string>& arguments, const std::string& stdinPath,
                  const std::string& stdoutPath, const std::string& stderrPath);

// Waits for it: its exit status, or 1000 + the signal that killed it (never
// an exit status, so a test can tell "exited 130" from "killed by SIGINT").
int waitForPhongd(pid_t child);

}  // namespace phongd::test
