#include "MultipartBody.h"

#include <cctype>
#include <optional>
#include <vector>

namespace phongd {

namespace {

// Where holdMultipartType puts a multipart request's Content-Type aside. A
// client's own header of this name is dropped first: it never passes for one.
constexpr const char* kHeldType = "Phongd-Held-Content-Type";

// httplib's limits on a part: a header line's length, and the parts' count.
constexpr std::size_t kMaxHeaderLine = CPPHTTPLIB_HEADER_MAX_LENGTH;
constexpr std::size_t kMaxParts = CPPHTTPLIB_MULTIPART_FORM_DATA_FILE_MAX_COUNT;

constexpr std::string_view kLineEnd = "\r\n";

bool isSpaceOrTab(char c) { return c == ' ' || c == '\t'; }

std::string_view unquoted(std::string_view s) {
    return s.size() >= 2 && s.front() == '"' && s.back() == '"' ? s.substr(1, s.size() - 2) : s;
}

bool startsWithNoCase(std::string_view s, std::string_view prefix) {
    if (s.size() < prefix.size()) return false;
    for (std::size_t i = 0; i < prefix.size(); ++i) {
        if (std::tolower(static_cast<unsigned char>(s[i])) != std::tolower(static_cast<unsigned char>(prefix[i]))) {
            return false;
        }
    }
    return true;
}

// "name: value" as a header line must be: httplib's parse_header, by its
// own checks of a field's name and value.
bool isHeaderLine(std::string_view line) {
    while (!line.empty() && isSpaceOrTab(line.back())) line.remove_suffix(1);
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) return false;
    std::string_view value = line.substr(colon + 1);
    while (!value.empty() && isSpaceOrTab(value.front())) value.remove_prefix(1);
    return httplib::detail::fields::is_field_name(std::string(line.substr(0, colon))) &&
           httplib::detail::fields::is_field_value(std::string(value));
}

// The pieces of `s` between `separator`s, each trimmed, empty ones left out:
// httplib's split, which reads the disposition's parameters.
std::vector<std::string_view> pieces(std::string_view s, char separator) {
    std::vector<std::string_view> out;
    httplib::detail::split(s.data(), s.data() + s.size(), separator,
                           [&](const char* begin, const char* end) { out.emplace_back(begin, std::size_t(end - begin)); });
    return out;
}

// What a part's headers say of it.
struct PartHead {
    std::string name;
    std::string filename;
    std::string contentType;
};

// One header line into `head`; false where the part is not valid for it.
bool readHeaderLine(std::string_view line, PartHead& head) {
    if (!isHeaderLine(line)) return false;
    constexpr std::string_view kType = "Content-Type:";
    constexpr std::string_view kDisposition = "Content-Disposition:";
    if (startsWithNoCase(line, kType)) {
        head.contentType = httplib::detail::trim_copy(std::string(line.substr(kType.size())));
        return true;
    }
    if (!startsWithNoCase(line, kDisposition)) return true;  // another header: checked, not kept
    std::string_view rest = line.substr(kDisposition.size());
    while (!rest.empty() && isSpaceOrTab(rest.front())) rest.remove_prefix(1);
    constexpr std::string_view kFormData = "form-data;";
    if (!startsWithNoCase(rest, kFormData)) return true;  // no form-data disposition: left as httplib leaves it
    rest.remove_prefix(kFormData.size());
    // Each parameter "key=value" (quotes taken off both); the first of a key counts.
    std::optional<std::string_view> name, filename, extended;
    for (const std::string_view parameter : pieces(rest, ';')) {
        const std::vector<std::string_view> sides = pieces(parameter, '=');
        if (sides.empty()) continue;
        const std::string_view key = unquoted(sides.front());
        const std::string_view value = sides.size() > 1 ? unquoted(sides.back()) : std::string_view();
        if (key == "name" && !name) name = value;
        else if (key == "filename" && !filename) filename = value;
        else if (key == "filename*" && !extended) extended = value;
    }
    if (!name) return false;
    head.name = std::string(*name);
    if (filename) head.filename = std::string(*filename);
    if (extended) {
        constexpr std::string_view kUtf8 = "UTF-8''";  // RFC 5987: only UTF-8
        if (extended->size() <= kUtf8.size() || !startsWithNoCase(*extended, kUtf8)) return false;
        head.filename = httplib::decode_path_component(std::string(extended->substr(kUtf8.size())));
    }
    return true;
}

}  // namespace

std::optional<std::string> readMultipartBody(std::string& body, std::string_view boundary,
                                             httplib::MultipartFormData& form) {
    // First where each part's headers say what it is and where its bytes lie;
    // then the parts made, the largest taking the body's own bytes (moved to
    // their start), so that a file set takes little more memory than its
    // body did, as when httplib built its parts piece by piece.
    struct Part {
        PartHead head;
        std::size_t begin;
        std::size_t end;
    };
    std::vector<Part> parts;
    const std::string first = "--" + std::string(boundary) + "\r\n";
    const std::string delimiter = "\r\n--" + std::string(boundary);
    const std::string_view text = body;
    std::size_t at = text.find(first);
    if (at == std::string_view::npos) return "no part starts with the boundary the Content-Type names";
    at += first.size();
    while (true) {
        PartHead head;
        while (true) {  // the part's header lines, up to an empty one
            const std::size_t end = text.find(kLineEnd, at);
            if (end == std::string_view::npos) return "a part's headers do not end";
            if (end - at > kMaxHeaderLine) {
                return "a part's header line is longer than " + std::to_string(kMaxHeaderLine) + " bytes";
            }
            const std::string_view line = text.substr(at, end - at);
            at = end + kLineEnd.size();
            if (line.empty()) break;
            if (!readHeaderLine(line, head)) return "a part's header is not valid: " + std::string(line.substr(0, 200));
        }
        if (parts.size() == kMaxParts) return "more than " + std::to_string(kMaxParts) + " parts";
        const std::size_t end = text.find(delimiter, at);
        if (end == std::string_view::npos) return "a part does not end with the boundary";
        parts.push_back({std::move(head), at, end});
        at = end + delimiter.size();
        const std::string_view after = text.substr(at, 2);
        if (after == "--") break;  // the last part; what follows is not read
        if (after != kLineEnd) return "a boundary is followed by neither a line's end nor \"--\"";
        at += kLineEnd.size();
    }
    std::size_t largest = 0;
    for (std::size_t k = 1; k < parts.size(); ++k) {
        if (parts[k].end - parts[k].begin > parts[largest].end - parts[largest].begin) largest = k;
    }
    std::vector<std::string> contents(parts.size());
    for (std::size_t k = 0; k < parts.size(); ++k) {
        if (k != largest) contents[k].assign(text.substr(parts[k].begin, parts[k].end - parts[k].begin));
    }
    body.resize(parts[largest].end);
    body.erase(0, parts[largest].begin);
    contents[largest] = std::move(body);
    for (std::size_t k = 0; k < parts.size(); ++k) {
        const PartHead& head = parts[k].head;
        if (head.filename.empty()) {
            form.fields.emplace(head.name, httplib::FormField{head.name, std::move(contents[k]), {}});
        } else {
            form.files.emplace(head.name,
                               httplib::FormData{head.name, std::move(contents[k]), head.filename, head.contentType, {}});
        }
    }
    return std::nullopt;
}

void holdMultipartType(httplib::Request& req) {
    req.headers.erase(kHeldType);
    if (!req.is_multipart_form_data()) return;
    std::string type = req.get_header_value("Content-Type");
    req.headers.erase("Content-Type");
    req.headers.emplace(kHeldType, std::move(type));
}

std::optional<std::string> readHeldMultipart(httplib::Request& req) {
    if (!req.has_header(kHeldType)) return std::nullopt;
    std::string type = req.get_header_value(kHeldType);
    req.headers.erase(kHeldType);
    req.headers.emplace("Content-Type", type);
    std::string boundary;
    if (!httplib::detail::parse_multipart_boundary(type, boundary)) return "the Content-Type names no boundary";
    std::optional<std::string> fault = readMultipartBody(req.body, boundary, req.form);
    std::string().swap(req.body);  // the parts hold their own bytes
    return fault;
}

}  // namespace phongd
