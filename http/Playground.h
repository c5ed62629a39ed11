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
constexpr const char* kPlaygroundRoutes[] = {"/", "/assets/{file}", "/favicon.ico"};
constexpr std::string_view kPlaygroundAssetPrefix = "/assets/";

// The page's Content-Security-Policy: everything from phongd itself, images
// also from the blob: and data: URLs the script makes of answers (and a
// script may read those back: connect-src, as the browser test reads the
// pixels), no inline script or style, no frames, no form posts, and no other
// page may frame it.
constexpr const char* kPlaygroundContentSecurityPolicy =
    "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' blob: data:; "
    "connect-src 'self' blob: data:; "
    "object-src 'none'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

struct PlaygroundFile {
    std::string_view body;
    const char* contentType;
    std::string etag;  // quoted, strong: a hash of body
};

// The file a GET of path serves ("/" is the page), or nothing.
std::optional<PlaygroundFile> playgroundFile(std::string_view path);

}  // namespace phongd
