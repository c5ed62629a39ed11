# The reference ray caster is the oracle for the GL path, so it must share no
# code with it that decides a pixel: every quoted #include in
# reference/ is either the reference's own header or one of these.
#   Scene.h, Overloaded.h: the scene model, plain data both paths read.
#   Texture.h: the scene's textures and how a texel is looked up: a
#     specification both paths follow (the GL path through its sampler).
#   CreasedNormals.h: the normals a mesh without them is given (one per place,
#     creased at 60°: docs/scene-format.md), part of what the scene is, as a
#     texture's texels are: both paths shade that one surface. The rule is
#     tested on its own (CreasedNormalsTest), since compare cannot see it.
#   Image.h: the frame it returns.
#   RenderControl.h, RenderError.h, Admission.h: when to stop, and in what
#     chunks to work (a deadline, a cancel, refusing a hopeless scene); none of
#     them touches a value.
# Run by ctest as ReferenceSharesNoCodeWithTheGLPath: cmake -DREFERENCE_DIR=… -P this file.
cmake_minimum_required(VERSION 3.16)  # IN_LIST
set(allowed Scene.h Overloaded.h Texture.h CreasedNormals.h Image.h RenderControl.h RenderError.h Admission.h
            Illumination.h RayGeometry.h ReferenceRenderer.h AreaLightIntegral.h)
file(GLOB sources "${REFERENCE_DIR}/*.h" "${REFERENCE_DIR}/*.cpp")
if(NOT sources)
  message(FATAL_ERROR "no sources in ${REFERENCE_DIR}")
endif()
set(offending "")
foreach(source IN LISTS sources)
  file(STRINGS "${source}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*" "\\1" header "${line}")
    get_filename_component(name "${header}" NAME)
    if(NOT name IN_LIST allowed)
      list(APPEND offending "${source}: ${header}")
    endif()
  endforeach()
endforeach()
if(offending)
  list(JOIN offending "\n  " text)
  message(FATAL_ERROR "reference/ includes a header of the GL path:\n  ${text}")
endif()
list(LENGTH sources count)
message(STATUS "${count} files of reference/ include only the scene model and the reference's own headers")
