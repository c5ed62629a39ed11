#pragma once
// An OBJ's diffuse colour maps (an MTL's map_Kd): each file decoded once,
// through the same header checks and limits as a glTF image (TextureDecoding.h).
// MTL says nothing of filtering, and its "-clamp" option is off by default:
// phongd samples every map with wrap Repeat and filter Linear (Texture.h).
//
// OBJ's vt puts v = 0 at the image's bottom row; Texture.h (glTF's convention)
// puts it at the top row. The loader stores v' = 1 − v, which is the same
// point of the image, and Repeat makes the two agree outside [0, 1] too.
#include "Limits.h"
#include "Texture.h"

#include <map>
#include <memory>
#include <string>
#include <string_view>

namespace phongd {

class ObjTextures {
public:
    explicit ObjTextures(const Limits& limits) : m_limits(limits) {}

    // The texture of the file `name` (a name of the scene's file set) whose
    // bytes are `bytes`; nullptr with `problem` (plain words) where it is not
    // PNG or JPEG, is over a limit, or takes the OBJ's textures together past
    // Limits::maxTexturePixelsTotal.
    std::shared_ptr<const Texture> texture(const std::string& name, std::string_view bytes, std::string& problem);

private:
    const Limits& m_limits;
    std::map<std::string, std::shared_ptr<const Texture>> m_decoded;  // by file name
    long long m_pixels = 0;  // over every map decoded for the OBJ
};

}  // namespace phongd
