# The phongd executable: the CLI and the HTTP service.
add_executable(phongd main.cpp RenderCommand.cpp)
target_link_libraries(phongd PRIVATE phongd::renderer CLI11::CLI11 phongd_warnings)
set_target_properties(phongd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
