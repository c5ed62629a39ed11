#include "MeshUpload.h"

#include "FileSet.h"
#include "SceneDigest.h"
#include "SceneParser.h"
#include "WorkBudget.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <utility>
#include <vector>

namespace phongd {

namespace {

using nlohmann::json;

constexpr const char* kInvalidMesh = "urn:phongd:problem:invalid-mesh";

Problem refusal(int status, std::string detail, std::string type = "about:blank") {
    Problem p;
    p.status = status;
    p.type = std::move(type);
    p.detail = std::move(detail);
    return p;
}

// One problem at one place of the body.
Problem invalid(std::string pointer, std::string detail) {
    Problem p = refusal(422, "the mesh is not valid", kInvalidMesh);
    p.errors.push_back({std::move(pointer), std::move(detail)});
    return p;
}

std::string mediaType(const std::string& value) {
    std::string type = value.substr(0, value.find(';'));
    type.erase(0, type.find_first_not_of(" \t"));
    type.erase(type.find_last_not_of(" \t") + 1);
    std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return type;
}

bool isModelName(const std::string& name) {
    std::string extension = name.substr(std::min(name.size(), name.rfind('.')));
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return extension == ".gltf" || extension == ".glb" || extension == ".obj";
}

// What the upload is, before it is read as a mesh.
struct Upload {
    std::string id;
    json object;       // the mesh object of the scene it is read in
    std::string from;  // the prefix of the problems' pointers that names the body: "/objects/0" or its "file"
};

// The parts of a form as a file set, and the one model among them.
std::optional<Problem> readFileSet(const httplib::Request& req, MemoryFileSet& files, Upload& upload) {
    std::vector<std::pair<const std::string*, const std::string*>> parts;
    for (const auto& [name, part] : req.form.fields) parts.emplace_back(&name, &part.content);
    for (const auto& [name, part] : req.form.files) parts.emplace_back(&name, &part.content);
    std::sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return *a.first < *b.first; });
    std::string lines;  // what `sha256sum` prints for the parts, in name order
    std::vector<std::string> models;
    for (const auto& [name, content] : parts) {
        if (auto why = files.addView(*name, *content)) {  // the part stays in the request
            Problem p = refusal(why->overSize ? 413 : 422, "the part \"" + name->substr(0, 200) + "\" " + why->detail,
                                why->overSize ? "about:blank" : kInvalidMesh);
            p.errors.push_back({"", p.detail});
            return p;
        }
        lines += sha256Hex(*content) + "  " + *name + "\n";
        if (isModelName(*name)) models.push_back(*name);
    }
    if (models.size() != 1) {
        return invalid("", models.empty() ? "a file set needs one part named as a .gltf, .glb or .obj file: the mesh"
                                          : "a file set holds one mesh: parts \"" + models[0] + "\" and \"" + models[1] +
                                                "\" are both .gltf, .glb or .obj files");
    }
    upload.id = "sha256:" + sha256Hex(lines);
    upload.object = {{"type", "mesh"}, {"file", models[0]}};
    upload.from = "/objects/0/file";
    return std::nullopt;
}

// The fields of an inline mesh, as a JSON body.
std::optional<Problem> readInlineMesh(const std::string& body, Upload& upload) {
    json value = json::parse(body, nullptr, false);
    if (value.is_discarded()) {
        return refusal(400, "malformed JSON: the body is not a JSON document", "urn:phongd:problem:malformed-json");
    }
    if (!value.is_object()) return invalid("", "must be an object: {\"positions\": […], \"normals\": […], \"indices\": […]}");
    for (const auto& [key, _] : value.items()) {
        if (key != "positions" && key != "normals" && key != "indices") {
            return invalid("/" + key, "is not a field of an uploaded mesh (positions, normals, indices); "
                                      "its material and transform belong to the scene's object");
        }
    }
    upload.id = "sha256:" + sha256Hex(body);
    value["type"] = "mesh";
    upload.object = std::move(value);
    upload.from = "/objects/0";
    return std::nullopt;
}

// A problem of the scene the upload was read in, at its place in the body.
FieldProblem inBody(FieldProblem problem, const std::string& from) {
    if (problem.pointer.rfind(from, 0) == 0) {
        problem.pointer.erase(0, from == "/objects/0/file" ? problem.pointer.size() : from.size());
    } else {
        problem.pointer.clear();
    }
    return problem;
}

MeshUploadAnswer refused(Problem problem) {
    MeshUploadAnswer answer;
    answer.problem = std::move(problem);
    return answer;
}

}  // namespace

MeshUploadAnswer uploadMesh(const httplib::Request& req, MeshStore& store, const Limits& limits,
                            std::size_t maxBodyBytes, std::chrono::steady_clock::time_point deadline) {
    MeshUploadAnswer answer;
    Limits fileLimits = limits;
    fileLimits.maxFileSetBytes = maxBodyBytes;
    MemoryFileSet files(fileLimits);
    Upload upload;
    const std::string type = mediaType(req.get_header_value("Content-Type"));
    if (req.is_multipart_form_data()) {
        if (auto problem = readFileSet(req, files, upload)) return refused(std::move(*problem));
    } else if (type == "application/json") {
        if (auto problem = readInlineMesh(req.body, upload)) return refused(std::move(*problem));
    } else if (type == "model/gltf-binary" || type == "model/gltf+json" || type == "model/obj" || type == "text/plain") {
        const std::string name = type == "model/gltf-binary" ? "mesh.glb" : type == "model/gltf+json" ? "mesh.gltf" : "mesh.obj";
        if (auto why = files.addView(name, req.body)) {  // the body stays in the request
            return refused(refusal(why->overSize ? 413 : 422, "the mesh file " + why->detail));
        }
        upload.id = "sha256:" + sha256Hex(req.body);
        upload.object = {{"type", "mesh"}, {"file", name}};
        upload.from = "/objects/0/file";
    } else {
        return refused(refusal(415, "the body must be a mesh: model/gltf-binary (.glb), model/gltf+json (.gltf), model/obj "
                             "(.obj), application/json (positions, normals, indices), or multipart/form-data (a "
                             "file set: the mesh file and the files it names)"));
    }

    // Read as the one object of a scene, with every check a scene's mesh has.
    const std::string sceneText = json{{"objects", json::array({upload.object})}}.dump();
    WorkBudget budget(deadline, [&req] { return req.is_connection_closed(); });
    ParseResult parsed;
    try {
        WorkBudget::Scope scope(budget);
        parsed = parseScene(sceneText, limits, {}, files);
    } catch (const WorkBudgetSpent& spent) {
        if (spent.reason == WorkBudgetSpent::Reason::ClientGone) {
            return refused(refusal(503, "the client closed the connection; reading its mesh was stopped"));
        }
        return refused(refusal(504, "the mesh was not read within the deadline", "urn:phongd:problem:deadline"));
    }
    if (!parsed.ok()) {
        Problem p = refusal(422, parsed.problemsTruncated ? "the mesh is not valid (more problems not shown)"
                                                          : "the mesh is not valid",
                            kInvalidMesh);
        for (FieldProblem& problem : parsed.problems) p.errors.push_back(inBody(std::move(problem), upload.from));
        return refused(std::move(p));
    }

    Object& object = parsed.scene->objects.front();
    auto stored = std::make_shared<StoredMesh>();
    stored->mesh = std::move(std::get<TriangleMesh>(object.shape));
    stored->material = object.material;
    // The GL mesh cache's key, once here, not in every frame that draws it:
    // parseScene has set it already, as for every mesh it reads.
    if (stored->mesh.contentDigest.empty()) stored->mesh.contentDigest = meshDigest(stored->mesh);
    stored->bytes = storedMeshBytes(stored->mesh, stored->material);
    const std::size_t vertices = stored->mesh.positions.size() / 3;
    const std::size_t triangles = stored->mesh.indices.size() / 3;
    const std::size_t parts = std::max<std::size_t>(1, stored->mesh.parts.size());
    const std::size_t bytes = stored->bytes;
    const bool held = store.contains(upload.id);
    if (!store.insert(upload.id, std::move(stored))) {
        return refused(refusal(413, "the mesh takes " + std::to_string(bytes) + " bytes, and the service keeps at most " +
                                 std::to_string(store.stats().limitBytes) + " bytes of uploaded meshes"));
    }
    answer.status = held ? 200 : 201;
    answer.body = json{{"mesh", upload.id}, {"vertices", vertices}, {"triangles", triangles}, {"parts", parts},
                       {"bytes", bytes}}
                      .dump();
    return answer;
}

}  // namespace phongd
