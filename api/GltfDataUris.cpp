#include "GltfDataUris.h"

#include "Base64.h"
#include "BudgetedChars.h"

#include <nlohmann/json.hpp>

namespace phongd {

namespace {

using nlohmann::json;

// tinygltf 2.7.0's IsDataURI, word for word: the media types it decodes itself.
// A data: URI of any other type is not decoded by it (it looks for a file of
// that name, and finds none): it is left as it is here too.
constexpr std::string_view kTinygltfDataHeaders[] = {
    "data:application/octet-stream;base64,", "data:image/jpeg;base64,", "data:image/png;base64,",
    "data:image/bmp;base64,", "data:image/gif;base64,", "data:text/plain;base64,",
    "data:application/gltf-buffer;base64,"};

std::string_view headerOf(std::string_view uri) {
    for (std::string_view header : kTinygltfDataHeaders) {
        if (uri.substr(0, header.size()) == header) return header;
    }
    return {};
}

}  // namespace

bool isTinygltfDataUri(std::string_view uri) { return !headerOf(uri).empty(); }

DecodedDataUris decodeDataUris(std::string_view description, const std::function<bool(const std::string&)>& nameTaken) {
    DecodedDataUris result;
    // The bytes the lexer steps over are units of work (the uris are most of them).
    json document = json::parse(budgetedBegin(description), budgetedEnd(description), nullptr, false);
    if (!document.is_object()) {
        result.problem = "is not valid JSON";  // the description pass found it valid: not reached
        return result;
    }
    for (const std::string section : {"buffers", "images"}) {
        const auto records = document.find(section);
        if (records == document.end() || !records->is_array()) continue;
        for (std::size_t i = 0; i < records->size(); ++i) {
            json& record = (*records)[i];
            if (!record.is_object()) continue;
            const auto uri = record.find("uri");
            if (uri == record.end() || !uri->is_string()) continue;
            const std::string& text = uri->get_ref<const std::string&>();
            const std::string_view header = headerOf(text);
            if (header.empty()) continue;
            const std::string where = section + "[" + std::to_string(i) + "]";
            std::optional<std::string> bytes = decodeBase64(std::string_view(text).substr(header.size()));
            if (!bytes) {
                result.problem = where + ".uri is a data: URI whose base64 is not valid (RFC 4648, no white space)";
                return result;
            }
            // As tinygltf: a data: URI of no bytes is refused, and a buffer's
            // bytes must be as many as its byteLength says.
            if (bytes->empty()) {
                result.problem = where + ".uri is a data: URI of no bytes";
                return result;
            }
            const auto length = record.find("byteLength");
            if (section == "buffers" && length != record.end() && length->is_number_unsigned() &&
                length->get<unsigned long long>() != bytes->size()) {
                result.problem = where + ".uri holds " + std::to_string(bytes->size()) + " bytes, but its byteLength is " +
                                 std::to_string(length->get<unsigned long long>());
                return result;
            }
            // A name tinygltf keeps as it is (no '%' or '+' for it to decode).
            std::string name = "data-uri-" + section + "-" + std::to_string(i);
            while (nameTaken(name) || result.files.count(name)) name += "_";
            *uri = name;  // the long string freed here
            result.files.emplace(std::move(name), std::move(*bytes));
        }
    }
    result.description = document.dump();
    return result;
}

}  // namespace phongd
