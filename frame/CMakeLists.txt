# What every renderer hands back and honours: the frame (Image), when to stop
# (RenderControl) and whether to start at all (Admission), why it failed
# (RenderError), stage timings, and the allocator policy for frame-sized buffers. No GL, no planning.
add_library(phongd_frame STATIC Admission.cpp FrameMemory.cpp)
target_include_directories(phongd_frame PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phongd_frame PRIVATE phongd_warnings)
add_library(phongd::frame ALIAS phongd_frame)
