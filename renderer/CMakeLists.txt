# Contexts, GL objects, tessellation, the GL renderer, image encoding.
add_library(phongd_renderer STATIC
  AreaLightSampling.cpp
  context/ContextFactory.cpp
  context/EglContext.cpp
  context/OsMesaContext.cpp
  FaceCulling.cpp
  FrameMemory.cpp
  GLFunctions.cpp
  GLObjects.cpp
  GLRenderer.cpp
  GpuMesh.cpp
  ImageCompare.cpp
  ImageEncoder.cpp
  PngWriter.cpp
  reference/Illumination.cpp
  reference/RayGeometry.cpp
  reference/ReferenceRenderer.cpp
  RenderTarget.cpp
  SceneComparison.cpp
  SurfaceProgram.cpp
  Tessellation.cpp
  ViewTransform.cpp)
target_include_directories(phongd_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# libdeflate compresses PNG's zlib stream (PngWriter); Debian ships its
# pkg-config file, not a CMake package.
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# Only the backends' own libraries are linked: every gl* call goes through the
# table of GLFunctions, so neither libGL nor libOpenGL is needed.
target_link_libraries(phongd_renderer
  PUBLIC phongd::api
  PRIVATE phongd::shaders PkgConfig::EGL PkgConfig::OSMESA PkgConfig::OIIO PkgConfig::LIBDEFLATE
          phongd_warnings)
add_library(phongd::renderer ALIAS phongd_renderer)
