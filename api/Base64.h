#pragma once
// Base64 (RFC 4648, the standard alphabet) for the binary files a scene
// carries in a JSON string (a glTF asset). Strict: any character outside the
// alphabet, or padding anywhere but the end, makes the text invalid, so a
// corrupted upload is reported as such instead of decoding to a truncated file.
#include <optional>
#include <string>
#include <string_view>

namespace phongd {

// The decoded bytes, or nullopt when the text is not strict base64.
// Padding ("=") is optional; ASCII whitespace is not accepted.
std::optional<std::string> decodeBase64(std::string_view text);

// The padded base64 text of bytes: the heat map in a compare answer; tests
// and benches write scenes with it.
std::string encodeBase64(std::string_view bytes);

}  // namespace phongd
