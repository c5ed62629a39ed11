#include "Problem.h"

#include <nlohmann/json.hpp>

namespace phongd {

std::string Problem::toJson() const {
    nlohmann::json body = {{"type", type}, {"title", title.empty() ? statusTitle(status) : title}, {"status", status}};
    if (!detail.empty()) body["detail"] = detail;
    if (hasPosition) {
        body["byte"] = byte;
        body["line"] = line;
        body["column"] = column;
    }
    if (!errors.empty()) {
        nlohmann::json list = nlohmann::json::array();
        for (const FieldProblem& e : errors) list.push_back({{"pointer", e.pointer}, {"detail", e.detail}});
        body["errors"] = std::move(list);
    }
    // The client's own bytes can appear in a detail (a parse error's "last
    // read"); replace invalid UTF-8 rather than fail to answer.
    return body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

const char* statusTitle(int status) {
    switch (status) {
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 408: return "Request Timeout";
    case 411: return "Length Required";
    case 413: return "Content Too Large";
    case 414: return "URI Too Long";
    case 415: return "Unsupported Media Type";
    case 416: return "Range Not Satisfiable";
    case 422: return "Unprocessable Content";
    case 431: return "Request Header Fields Too Large";
    case 500: return "Internal Server Error";
    case 503: return "Service Unavailable";
    case 504: return "Gateway Timeout";
    default: return status >= 500 ? "Server Error" : "Client Error";
    }
}

}  // namespace phongd
