# Contexts, GL objects, tessellation, the GL renderer, image encoding.
add_library(phongd_renderer STATIC
  AreaLightSampling.cpp
  CostEstimate.cpp
  DepthMapping.cpp
  DepthRisk.cpp
  context/ContextFactory.cpp
  context/EglContext.cpp
  context/OsMesaContext.cpp
  ErrorModel.cpp
  FaceCulling.cpp
  FrameAnalysis.cpp
  FrameMemory.cpp
  GLFunctions.cpp
  GLObjects.cpp
  GLRenderer.cpp
  GpuMesh.cpp
  GpuTexture.cpp
  ImageCompare.cpp
  ImageEncoder.cpp
  LightUniforms.cpp
  OpenImageIOPlugin.cpp
  Planner.cpp
  PngWriter.cpp
  reference/AreaLightIntegral.cpp
  reference/Illumination.cpp
  reference/RayGeometry.cpp
  reference/ReferenceRenderer.cpp
  RenderTarget.cpp
  SceneComparison.cpp
  SurfaceProgram.cpp
  Tessellation.cpp
  VerifiedRender.cpp
  ViewTransform.cpp)
target_include_directories(phongd_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# libdeflate compresses PNG's zlib stream (PngWriter); Debian ships its
# pkg-config file, not a CMake package.
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# Only the backends' own libraries are linked: every gl* call goes through the
# table of GLFunctions, so neither libGL nor libOpenGL is needed.
# OpenImageIO is not linked: it comes with some 250 shared libraries that cost
# every process 0.3 s to load, so the jobs that need it go through a plugin,
# loaded at their first use (oiio/OiioPlugin.h). It is built beside the
# phongd executable, where OpenImageIOPlugin.cpp looks first.
add_library(phongd_oiio MODULE oiio/OiioPlugin.cpp)
target_link_libraries(phongd_oiio PRIVATE PkgConfig::OIIO phongd_warnings)
set_target_properties(phongd_oiio PROPERTIES PREFIX "lib" OUTPUT_NAME phongd_oiio
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
add_dependencies(phongd_renderer phongd_oiio)
target_compile_definitions(phongd_renderer PRIVATE
  PHONGD_BUILD_OIIO_PLUGIN="${PROJECT_BINARY_DIR}/libphongd_oiio.so")
target_link_libraries(phongd_renderer
  PUBLIC phongd::api
  PRIVATE phongd::shaders PkgConfig::EGL PkgConfig::OSMESA PkgConfig::LIBDEFLATE ${CMAKE_DL_LIBS}
          phongd_warnings)
add_library(phongd::renderer ALIAS phongd_renderer)
