#pragma once
// The exit statuses of every phongd subcommand, as --help and the README list
// them. Beyond 0 and 2 they are the BSD sysexits.h values, which scripts and
// service managers already know.
namespace phongd {

constexpr int kExitOk = 0;
constexpr int kExitInvalidScene = 2;  // the scene is malformed or invalid (its problems on stderr)
constexpr int kExitUsage = 64;        // EX_USAGE: a bad option or argument
constexpr int kExitNoInput = 66;      // EX_NOINPUT: the scene can't be read
constexpr int kExitFailure = 70;      // EX_SOFTWARE: the render failed (no GL context, a driver error)
constexpr int kExitCantCreate = 73;   // EX_CANTCREAT: the output can't be written
constexpr int kExitUnavailable = 69;  // EX_UNAVAILABLE: serve could not listen
constexpr int kExitInterrupted = 130;  // 128 + SIGINT: bench stopped by Ctrl-C (its rows kept)

// The same, for --help.
constexpr const char* kExitCodesHelp =
    "Exit status: 0 done; 2 invalid scene; 64 bad usage; 66 scene unreadable; 69 cannot listen; "
    "70 render failed; 73 output not writable; 130 bench interrupted (rows kept).";

}  // namespace phongd
