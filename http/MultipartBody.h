#pragma once
// A multipart/form-data body (a scene with its files, a mesh's file set) read
// whole, once httplib has received it as it receives any other body.
//
// httplib's own reader takes the body as it arrives and looks for each part's
// boundary a byte at a time (FormDataParser): on the 0.86 MB .glb of
// bench/mesh_path_speed.py that was 0.9 ms of CPU per request, on the
// connection's thread before the scene was read, the largest part of what the
// file set cost over the same mesh uploaded once. Here the boundaries are found
// by std::string_view::find (memchr, then one compare), and the parts come out
// as httplib's reader gives them: the same fields and files, names, file names,
// content types and bytes (MultipartBodyTest sends the same random bodies to a
// plain httplib server and compares), the same bodies refused. The parts'
// other headers are checked as httplib checks them but not kept: phongd reads
// none of them.
#include <httplib.h>

#include <optional>
#include <string>
#include <string_view>

namespace phongd {

// The parts of `body`, whose boundary is `boundary`, into `form`: nullopt, or
// why the body is no multipart/form-data body of that boundary (then `form`
// and `body` are as they were). The body's bytes are taken: its largest part
// keeps them, moved to their start; the others are copied.
std::optional<std::string> readMultipartBody(std::string& body, std::string_view boundary,
                                             httplib::MultipartFormData& form);

// Before the body is read (ServerCore's hook, headers in hand): a multipart
// request's Content-Type is put aside, so that httplib receives its body as
// bytes, into req.body, instead of parsing it on the way in.
void holdMultipartType(httplib::Request& req);

// Before the request's handler (httplib's pre-request hook, body in hand): the
// Content-Type put aside is put back, and the body read into req.form (its
// bytes then released: each part holds its own). nullopt where that was done
// or nothing was put aside; else why the body is not valid, for a 400.
std::optional<std::string> readHeldMultipart(httplib::Request& req);

}  // namespace phongd
