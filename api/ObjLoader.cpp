#include "ObjLoader.h"

#include "BudgetedObjReader.h"
#include "CreasedNormals.h"
#include "ObjNumbers.h"
#include "WorkBudget.h"
#include "ObjTextures.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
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
// textures[id]: material id's diffuse map, where it is drawn (else nullptr).
std::optional<std::string> groupByMaterial(const std::vector<int>& faceMaterial,
                                           const std::vector<tinyobj::material_t>& materials,
                                           const std::vector<std::shared_ptr<const Texture>>& textures,
                                           LoadedMesh& loaded) {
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
            part.material.colorTexture = textures[std::size_t(order[r])];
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
    FileSetMaterials(const FileSet& files, std::string_view objName, const Limits& limits)
        : m_files(files), m_objName(objName), m_textures(limits) {}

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
        tinyobj::LoadMtl(materialOfName, materials, &stream, warning, error);
        return true;
    }

    // The diffuse map (map_Kd) a material names, read from the set and
    // decoded; nullptr with `problem` set where it cannot be.
    std::shared_ptr<const Texture> texture(const std::string& reference) {
        const std::optional<std::string> bytes = read("map_Kd", reference);
        if (!bytes) return nullptr;
        std::string path = reference;
        std::replace(path.begin(), path.end(), '\\', '/');
        const std::string name = resolveReference(m_objName, path).name;
        std::string why;
        auto decoded = m_textures.texture(name, *bytes, why);
        if (!decoded) problem = "map_Kd \"" + reference.substr(0, 200) + "\" (the file \"" + name + "\") " + why;
        return decoded;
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

private:
    const FileSet& m_files;
    std::string m_objName;
    ObjTextures m_textures;
};

// One OBJ document read (its materials through `materialReader`) and
// checked; `files`, where the materials come from a file set, is asked after
// the library has read the text whether a file it names was refused, and
// gives each material's diffuse map.
LoadedMesh readObj(std::string_view obj, tinyobj::MaterialReader* materialReader, FileSetMaterials* files,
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
    const std::size_t texcoordCount = attrib.texcoords.size() / 2;

    // Every corner checked, and whether every one has a normal and a vt.
    std::size_t corners = 0;
    bool everyNormal = true;
    bool everyTexcoord = true;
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
            if (index.texcoord_index >= 0 && static_cast<std::size_t>(index.texcoord_index) >= texcoordCount) {
                return refuse("obj", where + " uses texture coordinate " + std::to_string(index.texcoord_index + 1) +
                                         " of " + std::to_string(texcoordCount));
            }
            if (index.texcoord_index < -1) return refuse("obj", where + " uses a texture coordinate before the first");
            everyNormal = everyNormal && index.normal_index >= 0;
            everyTexcoord = everyTexcoord && index.texcoord_index >= 0;
            ++corners;
        }
    }
    if (corners == 0) return refuse("obj", "has no faces (points and lines are not drawn)");
    for (tinyobj::real_t value : attrib.vertices) {
        if (!std::isfinite(value)) return refuse("obj", "has a vertex that is not finite as a 32-bit float");
    }

    // Each material's diffuse map (ObjTextures.h), from a file set only: an
    // inline OBJ has no files to name. Every map a material names must be a
    // file of the set and decode, drawn or not.
    std::vector<std::shared_ptr<const Texture>> textures(materials.size());
    if (files) {
        for (std::size_t i = 0; i < materials.size(); ++i) {
            if (materials[i].diffuse_texname.empty()) continue;
            textures[i] = files->texture(materials[i].diffuse_texname);
            if (!textures[i]) {
                loaded.problem = MeshFileProblem{"obj", *files->problem, files->missingFile};
                return loaded;
            }
        }
    }
    // A map is read by the corners' vt: where some corner has none, the maps
    // are not drawn (as a glTF primitive without TEXCOORD_0), and no vertex
    // is split for them.
    const bool drawMaps = everyTexcoord && std::any_of(textures.begin(), textures.end(), [](const auto& t) { return t; });
    if (!drawMaps) std::fill(textures.begin(), textures.end(), nullptr);

    TriangleMesh& mesh = loaded.mesh;
    mesh.indices.reserve(corners);
    // Without a normal at every corner, every normal is computed: smooth
    // across soft edges, apart across hard ones (CreasedNormals.h), over the
    // file's positions, so that a vt seam is no seam in the shading.
    CreasedNormals creased;
    if (!everyNormal) {
        std::vector<std::uint32_t> cornerPositions;
        cornerPositions.reserve(corners);
        for (const tinyobj::shape_t& shape : shapes) {
            for (const tinyobj::index_t& index : shape.mesh.indices) {
                cornerPositions.push_back(static_cast<std::uint32_t>(index.vertex_index));
            }
        }
        creased = creasedNormals(attrib.vertices, cornerPositions);
    }
    {
        // OBJ indexes positions, normals and vt apart; a mesh vertex is one
        // distinct corner: its position, its normal (the file's, or the one
        // computed for it) and its vt (where maps are drawn). Corners of one
        // position and different vt become separate vertices.
        struct Corner {
            std::uint32_t position, normal, texcoord;
            bool operator==(const Corner& o) const { return position == o.position && normal == o.normal && texcoord == o.texcoord; }
        };
        struct CornerHash {
            std::size_t operator()(const Corner& c) const {
                return std::hash<std::uint64_t>()(std::uint64_t(c.position) << 32 | c.normal) ^ (std::size_t(c.texcoord) * 0x9e3779b97f4a7c15ull);
            }
        };
        std::unordered_map<Corner, std::uint32_t, CornerHash> vertexOfCorner;
        vertexOfCorner.reserve(std::min(corners, static_cast<std::size_t>(limits.maxMeshVertices)));
        std::size_t cornerIndex = 0;
        for (const tinyobj::shape_t& shape : shapes) {
            for (const tinyobj::index_t& index : shape.mesh.indices) {
                const std::uint32_t normal =
                    everyNormal ? std::uint32_t(index.normal_index) : creased.normalOfCorner[cornerIndex];
                ++cornerIndex;
                const Corner corner{std::uint32_t(index.vertex_index), normal,
                                    drawMaps ? std::uint32_t(index.texcoord_index) : 0u};
                auto [it, added] = vertexOfCorner.emplace(corner, static_cast<std::uint32_t>(vertexOfCorner.size()));
                if (added) {
                    if (vertexOfCorner.size() > static_cast<std::size_t>(limits.maxMeshVertices)) {
                        return refuse("obj", "has more than " + std::to_string(limits.maxMeshVertices) +
                                                 " distinct corners (position, normal, vt): a mesh may have at most that many vertices");
                    }
                    for (int c = 0; c < 3; ++c) {
                        mesh.positions.push_back(attrib.vertices[3 * std::size_t(index.vertex_index) + c]);
                        if (!everyNormal) {
                            mesh.normals.push_back(creased.normals[3 * std::size_t(normal) + c]);
                            continue;
                        }
                        const float n = attrib.normals[3 * std::size_t(index.normal_index) + c];
                        if (!std::isfinite(n)) return refuse("obj", "has a normal that is not finite as a 32-bit float");
                        mesh.normals.push_back(n);
                    }
                    if (drawMaps) {
                        const float u = attrib.texcoords[2 * std::size_t(index.texcoord_index)];
                        const float v = attrib.texcoords[2 * std::size_t(index.texcoord_index) + 1];
                        if (!std::isfinite(u) || !std::isfinite(v)) {
                            return refuse("obj", "has a texture coordinate that is not finite as a 32-bit float");
                        }
                        // OBJ's v = 0 is the image's bottom row, Texture.h's its top (ObjTextures.h).
                        mesh.texcoords.insert(mesh.texcoords.end(), {u, 1.0f - v});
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
    if (auto bad = groupByMaterial(faceMaterial, materials, textures, loaded)) return refuse("mtl", *bad);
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
    // The MTL libraries and the diffuse colour maps (map_Kd) are files of the
    // set, named relative to the OBJ's folder; readObj reads and decodes them.
    FileSetMaterials materials(files, name, limits);
    return readObj(obj, &materials, &materials, limits);
}

}  // namespace phongd
