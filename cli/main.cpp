// phongd: `render` one scene to a file, or `serve` scenes over HTTP.
#include "BenchChart.h"
#include "BenchCommand.h"
#include "BuildInfo.h"
#include "ExitCodes.h"
#include "CompareCommand.h"
#include "FrameMemory.h"
#include "LimitOptions.h"
#include "OpenImageIOPlugin.h"
#include "PlanCommand.h"
#include "RenderCommand.h"
#include "ServeCommand.h"

#include <CLI/CLI.hpp>

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

extern char** environ;

namespace {

// --backend and --egl-device, the same for every subcommand that makes a context.
void addContextOptions(CLI::App* command, phongd::ContextOptions& context, int& eglDevice) {
    static const std::map<std::string, phongd::Backend> backends{
        {"auto", phongd::Backend::Auto}, {"egl", phongd::Backend::Egl}, {"osmesa", phongd::Backend::OsMesa}};
    // A transform of our own: CLI11's CheckedTransformer prints its map
    // ({auto->0, …}) in --help and in its error.
    command->add_option("--backend", context.backend, "auto (EGL, then OSMesa), egl or osmesa")
        ->transform([](std::string name) {
            const std::string given = name;
            for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
            const auto found = backends.find(name);
            if (found == backends.end()) throw CLI::ValidationError("\"" + given + "\" is not auto, egl or osmesa");
            return std::to_string(static_cast<int>(found->second));
        })
        ->type_name("auto|egl|osmesa")
        ->envname("PHONGD_BACKEND");
    command->add_option("--egl-device", eglDevice, "index of the EGL device to use (default: the first)")
        ->envname("PHONGD_EGL_DEVICE");
}

// Visits every option of app and of its subcommands.
template <typename Visit> void forEachOption(const CLI::App& app, const Visit& visit) {
    for (const CLI::Option* option : app.get_options()) visit(*option);
    for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
        forEachOption(*command, visit);
    }
}

bool givenOnTheCommandLine(const CLI::Option& option, int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        for (const std::string& name : option.get_lnames()) {
            const std::string flag = "--" + name;
            if (std::strcmp(argv[i], flag.c_str()) == 0 || std::strncmp(argv[i], (flag + "=").c_str(), flag.size() + 1) == 0) {
                return true;
            }
        }
    }
    return false;
}

// CLI11 names the flag ("--port: Value 70000 not in range") even where the
// value came from its environment variable; a user who never typed --port
// needs to read PHONGD_PORT. Returns the message with the variable's name, or
// "" when no environment variable is to blame.
std::string blameTheEnvironment(const CLI::App& app, const std::string& message, int argc, char** argv) {
    std::string blamed;
    forEachOption(app, [&](const CLI::Option& option) {
        const std::string variable = option.get_envname();
        if (!blamed.empty() || variable.empty() || !std::getenv(variable.c_str())) return;
        if (givenOnTheCommandLine(option, argc, argv)) return;
        const std::string flag = option.get_name();
        const std::size_t at = message.find(flag);
        const std::size_t end = at + flag.size();
        const bool whole = at != std::string::npos && (end == message.size() || message[end] == ':' || message[end] == ' ');
        if (whole) blamed = std::string(message).replace(at, flag.size(), variable);
    });
    return blamed;
}

// PHONGD_* variables that no option reads: usually a typo (PHONGD_WORKER),
// which would otherwise be ignored in silence.
std::vector<std::string> unknownVariables(const CLI::App& app) {
    // Read by phongd outside the options: the chart's gnuplot, the OpenImageIO plugin.
    std::set<std::string> known{"PHONGD_GNUPLOT", "PHONGD_OIIO_PLUGIN"};
    forEachOption(app, [&](const CLI::Option& option) {
        if (!option.get_envname().empty()) known.insert(option.get_envname());
    });
    std::vector<std::string> unknown;
    for (char** entry = environ; entry && *entry; ++entry) {
        const std::string text = *entry;
        const std::string name = text.substr(0, text.find('='));
        if (name.rfind("PHONGD_", 0) == 0 && !known.count(name)) unknown.push_back(name);
    }
    return unknown;
}

}  // namespace

int main(int argc, char** argv) {
    phongd::retainFreedFrameMemory();
    phongd::installTextureDecoder();  // a scene's texture files decode when it is parsed
    CLI::App app{"phongd: a headless shading service (Phong illumination, flat/Gouraud/Phong shading)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("phongd ") + phongd::buildVersion() + " (commit " +
                                          phongd::buildCommit() + ")");

    phongd::RenderCommandOptions render;
    int renderEglDevice = -1;
    CLI::App* renderCommand = app.add_subcommand("render", "render SCENE.json to an image file");
    renderCommand->add_option("scene", render.scenePath, "scene JSON file, or - for standard input")->required();
    renderCommand->add_option("-o,--output", render.outputPath, "image file to write, or - for standard output")
        ->required();
    addContextOptions(renderCommand, render.context, renderEglDevice);
    renderCommand->add_flag("-v,--verbose", render.verbose,
                            "also print the plan of each object, the backend and the stage timings");
    phongd::addLimitOptions(renderCommand, render.limits);

    phongd::CompareCommandOptions compare;
    int compareEglDevice = -1;
    CLI::App* compareCommand =
        app.add_subcommand("compare", "render SCENE.json with its method and with the reference; print the error as JSON");
    compareCommand->add_option("scene", compare.scenePath, "scene JSON file, or - for standard input")->required();
    compareCommand->add_option("--heatmap", compare.heatmapPath, "also write the error heat map to this PNG file");
    compareCommand->add_option("--repeat", compare.repeat, "render the method this many times; report the median time")
        ->check(CLI::Range(1, 1000));
    addContextOptions(compareCommand, compare.context, compareEglDevice);
    phongd::addLimitOptions(compareCommand, compare.limits);

    phongd::PlanCommandOptions plan;
    CLI::App* planCommand = app.add_subcommand(
        "plan", "print what \"auto\" chooses for SCENE.json (methods, levels, samples) and the predicted error");
    planCommand->add_option("scene", plan.scenePath, "scene JSON file, or - for standard input")->required();
    planCommand->add_flag("--text", plan.text, "print the plan as lines for people instead of JSON");
    phongd::addLimitOptions(planCommand, plan.limits);

    phongd::BenchCommandOptions bench;
    int benchEglDevice = -1;
    CLI::App* benchCommand = app.add_subcommand(
        "bench", "sweep methods, levels, samples and budgets over SCENE.json files: time and error of each, "
                 "as CSV and a chart (docs/accuracy.md)");
    benchCommand->add_option("scenes", bench.scenePaths, "scene JSON files")->required()->check(CLI::ExistingFile);
    benchCommand->add_option("--methods", bench.methods, "methods to sweep")
        ->delimiter(',')->check(CLI::IsMember({"flat", "gouraud", "phong", "auto"}))->capture_default_str();
    benchCommand->add_option("--levels", bench.levels, "tessellation levels, for flat, gouraud and phong")
        ->delimiter(',')->check(CLI::Range(1, 512))->capture_default_str();
    benchCommand->add_option("--samples", bench.samples, "area-light samples (scenes with area lights only)")
        ->delimiter(',')->check(CLI::Range(1, 256))->capture_default_str();
    benchCommand->add_option("--budgets", bench.budgets,
                             "max_error values for \"auto\", e.g. 0.5/255,2/255 or 0.01 (default: the scene's)")
        ->delimiter(',')->check([](const std::string& text) {
            return phongd::parseBudget(text) > 0.0 ? std::string() : "a budget is a positive number or N/255";
        });
    benchCommand->add_option("--repeat", bench.repeat, "timed frames per run (the median is reported)")
        ->check(CLI::Range(1, 1000))->capture_default_str();
    benchCommand->add_option("--csv", bench.csvPath, "CSV file to write, one row per run")->required();
    benchCommand->add_option("--chart", bench.chartPath, "chart to draw, .svg or .png (one per scene when several)")
        ->check([](const std::string& path) {
            return phongd::isBenchChartPath(path) ? std::string() : "the chart is an .svg or a .png file";
        });
    addContextOptions(benchCommand, bench.context, benchEglDevice);
    phongd::addLimitOptions(benchCommand, bench.limits);

    phongd::ServiceConfig serve;
    int serveEglDevice = -1;
    CLI::App* serveCommand = app.add_subcommand("serve", "serve scenes over HTTP (README.md, \"The service\")");
    serveCommand->add_option("--host", serve.host, "address to listen on")->envname("PHONGD_HOST")
        ->capture_default_str();
    serveCommand->add_option("--port", serve.port, "port to listen on (0: any free port)")->envname("PHONGD_PORT")
        ->check(CLI::Range(0, 65535))->capture_default_str();
    addContextOptions(serveCommand, serve.context, serveEglDevice);
    serveCommand->add_option("--workers", serve.workers, "render workers, one GL context each (0: one per CPU)")
        ->envname("PHONGD_WORKERS")->check(CLI::Range(0, 64))->capture_default_str();
    serveCommand->add_option("--queue", serve.queueCapacity, "scenes that may wait for a worker; beyond: 503")
        ->envname("PHONGD_QUEUE")->check(CLI::Range(1, 10000))->capture_default_str();
    serveCommand->add_option("--reference-threads", serve.referenceThreads,
                             "CPU threads casting reference rays, one job each (0: one per CPU)")
        ->envname("PHONGD_REFERENCE_THREADS")->check(CLI::Range(0, 256))->capture_default_str();
    serveCommand->add_option("--max-connections", serve.maxConnections,
                             "open connections (a thread each); past it an idle one is closed, or 503")
        ->envname("PHONGD_MAX_CONNECTIONS")->check(CLI::Range(1, 100000))->capture_default_str();
    serveCommand->add_option("--max-connections-per-client", serve.maxConnectionsPerClient,
                             "open connections from one client address; past it its own idle one is closed, or 503 "
                             "(0: no bound of its own, as behind a proxy)")
        ->envname("PHONGD_MAX_CONNECTIONS_PER_CLIENT")->check(CLI::Range(0, 100000))->capture_default_str();
    serveCommand->add_option("--request-timeout-ms", serve.requestTimeoutMs,
                             "a whole request, head and body, from its first byte; 408 past it")
        ->envname("PHONGD_REQUEST_TIMEOUT_MS")->check(CLI::Range(1, 3600000))->capture_default_str();
    serveCommand->add_option("--drain-ms", serve.drainMs, "after SIGTERM, how long requests in flight may finish")
        ->envname("PHONGD_DRAIN_MS")->check(CLI::Range(0, 3600000))->capture_default_str();
    serveCommand->add_option("--unready-ms", serve.unreadyMs,
                             "after SIGTERM, how long /v1/ready answers 503 while connections are still accepted")
        ->envname("PHONGD_UNREADY_MS")->check(CLI::Range(0, 3600000))->capture_default_str();
    serveCommand->add_option("--max-body-bytes", serve.maxBodyBytes, "largest request body")
        ->envname("PHONGD_MAX_BODY_BYTES")->capture_default_str();
    serveCommand->add_option("--max-body-bytes-in-flight", serve.maxBodyBytesInFlight,
                             "request bodies read or held at once, by Content-Length; beyond: 503")
        ->envname("PHONGD_MAX_BODY_BYTES_IN_FLIGHT")->capture_default_str();
    phongd::addLimitOptions(serveCommand, serve.limits);
    serveCommand->add_option("--read-timeout", serve.readTimeoutSeconds, "seconds to read a request")
        ->envname("PHONGD_READ_TIMEOUT")->check(CLI::Range(1, 3600))->capture_default_str();
    serveCommand->add_option("--write-timeout", serve.writeTimeoutSeconds, "seconds to write an answer")
        ->envname("PHONGD_WRITE_TIMEOUT")->check(CLI::Range(1, 3600))->capture_default_str();
    serveCommand->add_option("--keep-alive-timeout", serve.keepAliveTimeoutSeconds, "idle seconds a connection stays")
        ->envname("PHONGD_KEEP_ALIVE_TIMEOUT")->check(CLI::Range(0, 3600))->capture_default_str();
    serveCommand->add_option("--keep-alive-max", serve.keepAliveMaxRequests, "requests per connection")
        ->envname("PHONGD_KEEP_ALIVE_MAX")->check(CLI::Range(1, 1000000))->capture_default_str();
    serveCommand->add_option("--cache-bytes", serve.cacheBytes,
                             "encoded images kept by scene digest, answered without a render (0: none)")
        ->envname("PHONGD_CACHE_BYTES")->capture_default_str();
    serveCommand->add_option("--mesh-store-bytes", serve.meshStoreBytes,
                             "meshes uploaded by PUT /v1/meshes, kept for scenes to name by id (0: none)")
        ->envname("PHONGD_MESH_STORE_BYTES")->capture_default_str();
    serveCommand->add_option("--cors-origin", serve.corsOrigins,
                             "an origin whose pages may call the service (repeat, or comma-separated; * for any; "
                             "default: none)")
        ->envname("PHONGD_CORS_ORIGINS")->delimiter(',');
    serveCommand->add_option("--log-level", serve.logLevel,
                             "least level logged: info (every request), warning (failures only) or error")
        ->envname("PHONGD_LOG_LEVEL")->check(CLI::IsMember({"info", "warning", "error"}))->capture_default_str();
    serveCommand->add_option("--deadline-ms", serve.renderDeadlineMs, "a render's deadline from arrival; 504 past it")
        ->envname("PHONGD_DEADLINE_MS")->check(CLI::Range(1, 3600000))->capture_default_str();

    // The exit statuses once, under phongd --help: a subcommand made before
    // this line would copy the footer into its own help.
    app.footer(phongd::kExitCodesHelp);
    for (CLI::App* command : {renderCommand, compareCommand, planCommand, benchCommand, serveCommand}) {
        command->footer("Exit statuses: phongd --help.");
    }

    // CLI11 would say "A subcommand is required" of a misspelt one.
    const auto named = [&](const CLI::App* command) { return command->check_name(argv[1]); };
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands(named).empty()) {
        std::cerr << "phongd: unknown subcommand \"" << argv[1]
                  << "\"; the subcommands are render, compare, plan, bench and serve (phongd --help)\n";
        return phongd::kExitUsage;
    }

    // CLI11's own statuses (105, 106, …) mean nothing to a script: any
    // usage error is EX_USAGE; --help and --version are success.
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        if (const std::string blamed = blameTheEnvironment(app, error.what(), argc, argv); !blamed.empty()) {
            std::cerr << "phongd: " << blamed << "\n";
            return phongd::kExitUsage;
        }
        const int status = app.exit(error);
        return status == 0 ? phongd::kExitOk : phongd::kExitUsage;
    }
    const std::vector<std::string> unknown = unknownVariables(app);

    // CLI11 has no optional<int>: -1 stands for "the first device that works".
    for (auto [device, context] : {std::pair{renderEglDevice, &render.context},
                                   std::pair{compareEglDevice, &compare.context},
                                   std::pair{benchEglDevice, &bench.context},
                                   std::pair{serveEglDevice, &serve.context}}) {
        if (device >= 0) context->eglDevice = device;
    }
    if (!*serveCommand) {
        for (const std::string& name : unknown) {
            std::cerr << "phongd: warning: " << name << " is not a phongd variable; it is ignored\n";
        }
    }
    if (*renderCommand) return phongd::runRenderCommand(render);
    if (*compareCommand) return phongd::runCompareCommand(compare);
    if (*planCommand) return phongd::runPlanCommand(plan);
    if (*benchCommand) return phongd::runBenchCommand(bench);
    if (*serveCommand) return phongd::runServeCommand(serve, unknown);
    return EXIT_FAILURE;
}
