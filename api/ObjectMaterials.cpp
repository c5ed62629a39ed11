#include "ObjectMaterials.h"

namespace phongd {

std::vector<const Material*> surfaceMaterials(const Object& object) {
    const auto* mesh = std::get_if<TriangleMesh>(&object.shape);
    if (!mesh || mesh->parts.empty()) return {&object.material};
    std::vector<const Material*> materials;
    materials.reserve(mesh->parts.size());
    for (const MeshPart& part : mesh->parts) materials.push_back(&part.material);
    return materials;
}

bool hasColorTexture(const Object& object) {
    for (const Material* material : surfaceMaterials(object)) {
        if (material->colorTexture) return true;
    }
    return false;
}

}  // namespace phongd
