# The GL path: contexts (EGL, OSMesa), GL objects, programs, the mesh and
# texture uploads, the render target and readback, and the GL renderer that
# draws a scene's plan.
add_library(phongd_gl STATIC
  context/ContextFactory.cpp
  context/EglContext.cpp
  context/OsMesaContext.cpp
  GLFunctions.cpp
  GLObjects.cpp
  GLRenderer.cpp
  GpuMesh.cpp
  GpuTexture.cpp
  LightUniforms.cpp
  RenderTarget.cpp
  SurfaceProgram.cpp)
target_include_directories(phongd_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Only the backends' own libraries are linked: every gl* call goes through the
# table of GLFunctions, so neither libGL nor libOpenGL is needed.
target_link_libraries(phongd_gl
  PUBLIC phongd::plan phongd::geometry phongd::frame phongd::api
  PRIVATE phongd::image phongd::shaders PkgConfig::EGL PkgConfig::OSMESA phongd_warnings)
add_library(phongd::gl ALIAS phongd_gl)
