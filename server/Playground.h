#pragma once
// The playground page (docs/playground.md): the files web/build.mjs bundles
// from web/src, embedded at build time and served at GET / and /assets/FILE.
// No HTTP here: HttpService answers with what playgroundFile() finds.
#include <optional>
#include <string>
#include <string_view>

namespace phongd {

// The playground's routes, as api/openapi.json names them (the contract test
// reads them from here). kPlaygroundAssetPrefix is the second without "{file}".
constexpr const char* kPlaygroundRoutes[] = {"/", "/assets/{file}"};
constexpr std::string_view kPlaygroundAssetPrefix = "/assets/";

struct PlaygroundFile {
    std::string_view body;
    const char* contentType;
    std::string etag;  // quoted, strong: a hash of body
};

// The file a GET of path serves ("/" is the page), or nothing.
std::optional<PlaygroundFile> playgroundFile(std::string_view path);

}  // namespace phongd
