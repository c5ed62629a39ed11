#pragma once
// OpenImageIO's jobs, through libphongd_oiio.so (image/oiio/OiioPlugin.h
// says why it is a plugin), loaded at the first call of any of these.
//
// The plugin is looked for, in order: the file $PHONGD_OIIO_PLUGIN names;
// libphongd_oiio.so beside the running executable; ../lib/phongd/ from it (an
// installed layout); the build tree it was built in. Each call throws
// std::runtime_error when the plugin can't be loaded (saying where it looked)
// or when OpenImageIO fails. Safe to call from any thread.
#include "oiio/OiioPlugin.h"

#include <cstdint>
#include <string>
#include <vector>

namespace phongd {

// EXR of an RGBA float frame whose rows are bottom-up.
std::vector<std::uint8_t> writeExrWithOpenImageIO(const float* rgba, int width, int height);

// ImageBufAlgo::compare of two RGB float images, rows top-down.
PhongdOiioCompareResult compareWithOpenImageIO(const float* a, const float* b, int width, int height,
                                               float failThreshold, float warnThreshold);

// Makes OpenImageIO the decoder of every scene's texture files
// (api/TextureDecoding.h). Idempotent; the plugin loads at the first decode.
void installTextureDecoder();

}  // namespace phongd
