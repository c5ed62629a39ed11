#pragma once
// The values /metrics may carry in a label. A label's every distinct value is
// a series kept until the process ends, so what a client sends (a method, a
// status an error path set) is mapped onto a closed set, "other" for the rest;
// and a value from elsewhere (the GL driver's name) is made valid UTF-8, since
// one invalid byte makes a scraper refuse the whole exposition.
#include <string>
#include <string_view>

namespace phongd {

// GET, HEAD, POST, PUT, DELETE, CONNECT, OPTIONS, TRACE, PATCH as they are
// (RFC 9110's methods and PATCH; methods are case-sensitive); "" (a request
// refused before its method was read) as it is; anything else "other".
std::string methodLabel(std::string_view method);

// A status code 100…599 as its digits; anything else "other".
std::string statusLabel(int status);

// text with every byte that is not part of well-formed UTF-8 replaced by '?'.
std::string utf8Label(std::string_view text);

}  // namespace phongd
