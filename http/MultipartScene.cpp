#include "MultipartScene.h"

#include <vector>

namespace phongd {

namespace {

constexpr const char* kScenePart = "scene";

Problem partProblem(int status, const std::string& name, const std::string& detail) {
    Problem p;
    p.status = status;
    p.type = status == 413 ? "about:blank" : "urn:phongd:problem:invalid-scene";
    p.detail = "the part \"" + name.substr(0, 200) + "\" " + detail;
    p.errors.push_back({"", p.detail});
    return p;
}

}  // namespace

std::optional<Problem> readMultipartScene(const httplib::MultipartFormData& form, MemoryFileSet& files,
                                          const std::string*& sceneText) {
    sceneText = nullptr;
    // A part with a filename (curl -F name=@path) is one of form.files, one
    // without (curl -F name=<path, or a browser's text field) one of form.fields.
    std::vector<std::pair<const std::string*, const std::string*>> parts;
    for (const auto& [name, part] : form.fields) parts.emplace_back(&name, &part.content);
    for (const auto& [name, part] : form.files) parts.emplace_back(&name, &part.content);
    for (const auto& [name, content] : parts) {
        if (*name == kScenePart) {
            if (sceneText) return partProblem(422, *name, "is given twice: a request holds one scene");
            sceneText = content;
            continue;
        }
        if (auto refused = files.addView(*name, *content)) {  // the part stays in the request
            return partProblem(refused->overSize ? 413 : 422, *name, refused->detail);
        }
    }
    if (!sceneText) {
        Problem p;
        p.status = 422;
        p.type = "urn:phongd:problem:invalid-scene";
        p.detail = "a multipart request needs a part named \"scene\": the scene's JSON";
        p.errors.push_back({"", p.detail});
        return p;
    }
    return std::nullopt;
}

}  // namespace phongd
