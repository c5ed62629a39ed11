#pragma once
// What a request's headers say, read before any body is read or any route
// runs: its id, its media type, its declared body, its validators and its
// expectation. HttpService::Impl::checkRequest (RequestChecks.cpp) answers
// from them.
#include <httplib.h>

#include <cstddef>
#include <string>

namespace phongd {

// A request id the client may choose (for tracing across services) when it is
// short and plain; otherwise phongd makes one.
std::string requestIdFor(const httplib::Request& req);

// A media type's type and subtype are case-insensitive (RFC 9110 §8.3.1), and
// optional white space may stand around the parameters' ';'.
bool isJsonContentType(const std::string& value);

// Whether the request declares a body over the limit. Decided from
// Content-Length alone, so a client that declares 100 MB and sends 1 byte is
// answered at once instead of after the read timeout, and no 100 Continue
// invites a body that would be refused.
bool declaresBodyOver(const httplib::Request& req, std::size_t limit);

// The body's declared length, once it is known to be within the limit.
std::size_t declaredLength(const httplib::Request& req);

// Whether If-None-Match names the ETag (RFC 9110 §13.1.2: weak comparison,
// so a W/ prefix is ignored; "*" matches any current representation).
bool ifNoneMatchMatches(const httplib::Request& req, const std::string& etag);

// Expect's one defined value, which is case-insensitive (RFC 9110 §10.1.1).
bool isContinueExpectation(std::string value);

// If-None-Match: * alone, which asks whether any image is held at all.
bool isAnyEtag(const httplib::Request& req);

// The answer to a body declared over the limit, before it is read or invited.
void answerBodyOverLimit(httplib::Response& res, std::size_t limit);

}  // namespace phongd
