#include "ObjLoader.h"

#include "BudgetedObjReader.h"
#include "ObjNumbers.h"
#include "WorkBudget.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace phongd {

namespace {

// What the text asks for, counted from its lines before tinyobjloader reads
// it: "v" lines are vertices, an "f" line of k corners gives k − 2 triangles.
struct ObjCounts {
    std::size_t vertices = 0;
    std::size_t triangles = 0;
    // Σ k² over the faces of k > 3 corners: the ear clipper's work.
    long long clippingWork = 0;
    std::size_t largestFace = 0;
    bool namesMaterialLibrary = false;
};

bool isBlank(char c) { return c == ' ' || c == '\t'; }

ObjCounts countObj(std::string_view text) {
    ObjCounts counts;
    std::size_t at = 0;
    while (at < text.size()) {
        checkWorkBudget();
        std::size_t end = text.find_first_of("\r\n", at);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(at, end - at);
        at = end + 1;
        while (!line.empty() && isBlank(line.front())) line.remove_prefix(1);
        auto keyword = [&](std::string_view word) {
            return line.size() > word.size() && line.substr(0, word.size()) == word && isBlank(line[word.size()]);
        };
        if (keyword("v")) {
            ++counts.vertices;
        } else if (keyword("f")) {
            std::size_t corners = 0;
            bool inToken = false;
            for (std::size_t i = 1; i < line.size(); ++i) {
                const bool blank = isBlank(line[i]);
                if (!blank && !inToken) ++corners;
                inToken = !blank;
            }
            if (corners >= 3) counts.triangles += corners - 2;
            // A line holds fewer corners than its bytes: no overflow.
            if (corners > 3) counts.clippingWork += static_cast<long long>(corners) * static_cast<long long>(corners);
            counts.largestFace = std::max(counts.largestFace, corners);
        } else if (keyword("mtllib")) {
            counts.namesMaterialLibrary = true;
        }
    }
    return counts;
}

std::string firstLine(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    if (line.size() > 200) line = line.substr(0, 200) + "…";
    return line;
}

// An MTL material in the model's terms. MTL's terms are each a colour,
// I = Ka·Ia + Kd·(N·L) + Ks·S; phongd's are a scalar times a colour. So kd is
// Kd's largest channel and Od = Kd / kd, ks and Os the same of Ks, and n = Ns.
// The ambient term is ka·Od: it takes Ka's largest channel, in Kd's hue.
std::optional<std::string> mapMaterial(const tinyobj::material_t& source, Material& material) {
    const std::string name = "material \"" + source.name.substr(0, 64) + "\"";
    auto check = [&](const tinyobj::real_t (&colour)[3], const char* field) -> std::optional<std::string> {
        for (tinyobj::real_t channel : colour) {
            if (!(channel >= 0.0f && channel <= 1.0f)) return name + "'s " + field + " must be in [0, 1]";
        }
        return std::nullopt;
    };
    if (auto bad = check(source.ambient, "Ka")) return bad;
    if (auto bad = check(source.diffuse, "Kd")) return bad;
    if (auto bad = check(source.specular, "Ks")) return bad;
    if (!(source.shininess >= 0.0f && std::isfinite(source.shininess))) return name + "'s Ns must be a finite number >= 0";
    auto split = [](const tinyobj::real_t (&colour)[3], double& scale, Color& hue) {
        scale = std::max({colour[0], colour[1], colour[2]});
        if (scale > 0.0) hue = Color(colour[0], colour[1], colour[2]) / scale;
    };
    split(source.diffuse, material.kd, material.color);
    split(source.specular, material.ks, material.specularColor);
    material.ka = std::max({source.ambient[0], source.ambient[1], source.ambient[2]});
    material.shininess = source.shininess;
    return std::nullopt;
}

// Reorders the triangles so that each material's are one run, and gives each
// run its part; a face without a material takes phongd's default.
std::optional<std::string> groupByMaterial(const std::vector<int>& faceMaterial,
                                           const std::vector<tinyobj::material_t>& materials, LoadedMesh& loaded) {
    // rank[id + 1]: the material's place in the order of first appearance (a
    // counting sort, linear in the faces however many materials there are).
    std::vector<int> rank(materials.size() + 1, -1);
    std::vector<int> order;  // material ids by first appearance
    std::vector<std::size_t> counts;
    for (int id : faceMaterial) {
        int& r = rank[std::size_t(id + 1)];
        if (r < 0) {
            r = static_cast<int>(order.size());
            order.push_back(id);
            counts.push_back(0);
        }
        ++counts[std::size_t(r)];
    }
    TriangleMesh& mesh = loaded.mesh;
    std::vector<std::size_t> next(order.size(), 0);
    std::size_t first = 0;
    for (std::size_t r = 0; r < order.size(); ++r) {
        MeshPart part{first, counts[r], Material{}};
        if (order[r] >= 0) {
            if (auto bad = mapMaterial(materials[std::size_t(order[r])], part.material)) return bad;
        }
        mesh.parts.push_back(part);
        next[r] = first;
        first += counts[r];
    }
    std::vector<std::uint32_t> grouped(mesh.indices.size());
    for (std::size_t t = 0; t < faceMaterial.size(); ++t) {
        const std::size_t to = next[std::size_t(rank[std::size_t(faceMaterial[t] + 1)])]++;
        std::copy_n(mesh.indices.begin() + std::ptrdiff_t(3 * t), 3, grouped.begin() + std::ptrdiff_t(3 * to));
    }
    mesh.indices = std::move(grouped);
    // The first material named is the object's base, as for a file of one.
    const auto named = std::find_if(order.begin(), order.end(), [](int id) { return id >= 0; });
    if (named != order.end()) loaded.material = mesh.parts[std::size_t(named - order.begin())].material;
    if (mesh.parts.size() == 1) mesh.parts.clear();  // one material: the object's own
    return std::nullopt;
}

// Reads the material library each "mtllib" names from the file set, by its
// name relative to the OBJ's folder. The first name that cannot be read stops
// the reading of materials and is the OBJ's problem (tinyobjloader itself only
// warns of a missing library).
class FileSetMaterials final : public tinyobj::MaterialReader {
public:
    FileSetMaterials(const FileSet& files, std::string_view objName) : m_files(files), m_objName(objName) {}

    bool operator()(const std::string& library, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* materialOfName, std::string* warning, std::string* error) override {
        if (problem) return false;
        const std::optional<std::string> bytes = read("mtllib", library);
        if (!bytes) return false;
        // As strict as an inline "mtl": a number that is not one is the OBJ's problem.
        if (auto bad = checkMtlNumbers(*bytes)) {
            problem = "mtllib \"" + library.substr(0, 200) + "\" " + *bad;
            return false;
        }
        std::istringstream stream(*bytes);
        const std::size_t first = materials->size();
        tinyobj::LoadMtl(materialOfName, materials, &stream, warning, error);
        for (std::size_t i = first; i < materials->size(); ++i) {
            if (!(*materials)[i].diffuse_texname.empty()) diffuseMaps.push_back((*materials)[i].diffuse_texname);
        }
        return true;
    }

    // The bytes of a file the OBJ or its MTL names (`what`: the keyword naming it).
    // OBJ and MTL name files by paths of the system that wrote them: a '\'
    // (Windows) separates folders as a '/' does.
    std::optional<std::string> read(const char* what, const std::string& reference) {
        std::string path = reference;
        std::replace(path.begin(), path.end(), '\\', '/');
        const ResolvedName resolved = resolveReference(m_objName, path);
        if (resolved.problem) {
            problem = std::string(what) + " \"" + reference.substr(0, 200) + "\" " + *resolved.problem;
            return std::nullopt;
        }
        std::string why;
        const std::string* file = m_files.find(resolved.name, why);
        if (!file) {
            problem = std::string(what) + " names the file \"" + resolved.name + "\", which is not among the scene's files" +
                      (why.empty() ? "" : ": " + why);
            missingFile = resolved.name;
            return std::nullopt;
        }
        return *file;
    }

    std::optional<std::string> problem;
    std::string missingFile;
    std::vector<std::string> diffuseMaps;  // the map_Kd of every material read, as written

private:
    const FileSet& m_files;
    std::string m_objName;
};

// One OBJ document read (its materials through `materialReader`) and
// checked; `files`, where the materials come from a file set, is asked after
// the library has read the text whether a file it names was refused.
LoadedMesh readObj(std::string_view obj, tinyobj::MaterialReader* materialReader, const FileSetMaterials* files,
                   const Limits& limits) {
    LoadedMesh loaded;
    auto refuse = [&](const char* field, std::string detail) {
        loaded.mesh = TriangleMesh{};
        loaded.problem = MeshFileProblem{field, std::move(detail), {}};
        return loaded;
    };
    const ObjCounts counts = countObj(obj);
    if (counts.vertices > static_cast<std::size_t>(limits.maxMeshVertices)) {
        return refuse("obj", "has " + std::to_string(counts.vertices) + " vertices: a mesh may have at most " +
                                 std::to_string(limits.maxMeshVertices));
    }
    if (counts.triangles > static_cast<std::size_t>(limits.maxTriangles)) {
        return refuse("obj", "has faces of " + std::to_string(counts.triangles) + " triangles: a scene may have at most " +
                                 std::to_string(limits.maxTriangles));
    }
    if (counts.clippingWork > kMaxObjClippingWork) {
        // Refused before any face is cut: the cutting is what costs.
        return refuse("obj", "has faces too large to cut into triangles: the squares of their corner counts sum to " +
                                 std::to_string(counts.clippingWork) + " (the largest face has " +
                                 std::to_string(counts.largestFace) + " corners), at most " +
                                 std::to_string(kMaxObjClippingWork) + "; split large faces into smaller ones");
    }
    if (auto bad = checkObjNumbers(obj)) return refuse("obj", *bad);

    BudgetedObjReader reader;
    const bool parsed = reader.parse(obj, materialReader, /*triangulate*/ true);
    if (files && files->problem) {
        loaded.problem = MeshFileProblem{"obj", *files->problem, files->missingFile};
        return loaded;
    }
    if (!parsed) return refuse("obj", "is not an OBJ document phongd can read: " + firstLine(reader.Error()));
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const std::vector<tinyobj::shape_t>& shapes = reader.GetShapes();
    const std::vector<tinyobj::material_t>& materials = reader.GetMaterials();
    const std::size_t vertexCount = attrib.vertices.size() / 3;
    const std::size_t normalCount = attrib.normals.size() / 3;

    // Every corner checked, and whether every one has a normal.
    std::size_t corners = 0;
    bool everyNormal = true;
    for (const tinyobj::shape_t& shape : shapes) {
        const auto& faces = shape.mesh.num_face_vertices;
        if (std::any_of(faces.begin(), faces.end(), [](unsigned char n) { return n != 3; })) {
            return refuse("obj", "has a face that could not be cut into triangles");
        }
        for (const tinyobj::index_t& index : shape.mesh.indices) {
            checkWorkBudget();
            const std::string where = "face " + std::to_string(corners / 3 + 1);
            if (index.vertex_index < 0 || static_cast<std::size_t>(index.vertex_index) >= vertexCount) {
                return refuse("obj", where + " uses vertex " + std::to_string(index.vertex_index + 1) +
                                         " of " + std::to_string(vertexCount));
            }
            if (index.normal_index >= 0 && static_cast<std::size_t>(index.normal_index) >= normalCount) {
                return refuse("obj", where + " uses normal " + std::to_string(index.normal_index + 1) +
                                         " of " + std::to_string(normalCount));
            }
            if (index.normal_index < -1) return refuse("obj", where + " uses a normal before the first");
            everyNormal = everyNormal && index.normal_index >= 0;
            ++corners;
        }
    }
    if (corners == 0) return refuse("obj", "has no faces (points and lines are not drawn)");
    for (tinyobj::real_t value : attrib.vertices) {
        if (!std::isfinite(value)) return refuse("obj", "has a vertex that is not finite as a 32-bit float");
    }

    TriangleMesh& mesh = loaded.mesh;
    mesh.indices.reserve(corners);
    if (!everyNormal) {
        // Positions as the file numbers them; normals computed (area-weighted)
        // over the faces that share each vertex, as for an inline mesh.
        mesh.positions.assign(attrib.vertices.begin(), attrib.vertices.end());
        for (const tinyobj::shape_t& shape : shapes) {
            for (const tinyobj::index_t& index : shape.mesh.indices) {
                mesh.indices.push_back(static_cast<std::uint32_t>(index.vertex_index));
            }
        }
    } else {
        // OBJ indexes positions and normals apart; a mesh vertex is one pair.
        std::unordered_map<std::uint64_t, std::uint32_t> vertexOfPair;
        vertexOfPair.reserve(std::min(corners, static_cast<std::size_t>(limits.maxMeshVertices)));
        for (const tinyobj::shape_t& shape : shapes) {
            for (const tinyobj::index_t& index : shape.mesh.indices) {
                const std::uint64_t pair = std::uint64_t(std::uint32_t(index.vertex_index)) << 32 |
                                           std::uint32_t(index.normal_index);
                auto [it, added] = vertexOfPair.emplace(pair, static_cast<std::uint32_t>(vertexOfPair.size()));
                if (added) {
                    if (vertexOfPair.size() > static_cast<std::size_t>(limits.maxMeshVertices)) {
                        return refuse("obj", "has more than " + std::to_string(limits.maxMeshVertices) +
                                                 " distinct vertex and normal pairs: a mesh may have at most that many vertices");
                    }
                    for (int c = 0; c < 3; ++c) {
                        mesh.positions.push_back(attrib.vertices[3 * std::size_t(index.vertex_index) + c]);
                        const float n = attrib.normals[3 * std::size_t(index.normal_index) + c];
                        if (!std::isfinite(n)) return refuse("obj", "has a normal that is not finite as a 32-bit float");
                        mesh.normals.push_back(n);
                    }
                }
                mesh.indices.push_back(it->second);
            }
        }
    }

    // Each usemtl group its MTL material: the triangles regrouped by material,
    // in the order each material first appears, one part per material.
    std::vector<int> faceMaterial;
    faceMaterial.reserve(corners / 3);
    for (const tinyobj::shape_t& shape : shapes) {
        for (int id : shape.mesh.material_ids) {
            faceMaterial.push_back(id >= 0 && static_cast<std::size_t>(id) < materials.size() ? id : -1);
        }
    }
    if (faceMaterial.size() != corners / 3) return refuse("obj", "has faces without a material slot");
    if (auto bad = groupByMaterial(faceMaterial, materials, loaded)) return refuse("mtl", *bad);
    return loaded;
}

}  // namespace

LoadedMesh loadObj(std::string_view obj, std::optional<std::string_view> mtl, const Limits& limits) {
    if (mtl && !countObj(obj).namesMaterialLibrary) {
        LoadedMesh loaded;
        loaded.problem = MeshFileProblem{"mtl", "is given, but the OBJ names no material library (an \"mtllib\" line)", {}};
        return loaded;
    }
    if (mtl) {
        if (auto bad = checkMtlNumbers(*mtl)) {
            LoadedMesh loaded;
            loaded.problem = MeshFileProblem{"mtl", *bad, {}};
            return loaded;
        }
    }
    std::istringstream library{mtl ? std::string(*mtl) : std::string()};
    tinyobj::MaterialStreamReader materials(library);
    return readObj(obj, &materials, nullptr, limits);
}

LoadedMesh loadObj(std::string_view obj, const FileSet& files, std::string_view name, const Limits& limits) {
    FileSetMaterials materials(files, name);
    LoadedMesh loaded = readObj(obj, &materials, &materials, limits);
    if (!loaded.ok()) return loaded;
    // The diffuse colour maps (map_Kd) the materials name: each must be a file
    // of the set, named relative to the OBJ's folder, as its MTL libraries are.
    // They are looked up here, and refused here when missing, so that an OBJ
    // is read alike whether or not its texture is drawn.
    for (const std::string& map : materials.diffuseMaps) {
        if (!materials.read("map_Kd", map)) {
            loaded.mesh = TriangleMesh{};
            loaded.problem = MeshFileProblem{"obj", *materials.problem, materials.missingFile};
            return loaded;
        }
    }
    return loaded;
}

}  // namespace phongd
