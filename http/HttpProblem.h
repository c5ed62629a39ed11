#pragma once
// A problem document (Problem.h) as the answer on an httplib response: every
// error the service answers goes through answer().
#include "Problem.h"

#include <httplib.h>

#include <string>
#include <utility>

namespace phongd {

inline void answer(httplib::Response& res, const Problem& problem) {
    res.status = problem.status;
    res.set_content(problem.toJson(), kProblemContentType);
}

inline Problem problem(int status, std::string detail, std::string type = "about:blank") {
    Problem p;
    p.status = status;
    p.type = std::move(type);
    p.detail = std::move(detail);
    return p;
}

}  // namespace phongd
