# Google Benchmark of the steady-state frame, stage by stage, on each backend.
# Run: build/bench/phongd_render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
find_package(benchmark REQUIRED)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
add_executable(phongd_render_bench RenderBench.cpp)
target_link_libraries(phongd_render_bench PRIVATE phongd::renderer benchmark::benchmark PkgConfig::LIBPNG
                      phongd_warnings)

add_executable(phongd_worker_bench WorkerLoopBench.cpp)
target_link_libraries(phongd_worker_bench PRIVATE phongd::renderer benchmark::benchmark phongd_warnings)

# Specialised programs against the general one, per kind of scene.
# Run: build/bench/phongd_specialisation_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
add_executable(phongd_specialisation_bench SpecialisationBench.cpp)
target_link_libraries(phongd_specialisation_bench PRIVATE phongd::renderer benchmark::benchmark phongd_warnings)

# The bare hand-written GL loop of the textbook frame, the baseline of every
# speed ratio (bench/figures.sh). Only the context, the GL entry points and the
# tessellation come from phongd.
add_executable(phongd_bare_loop_bench BareLoopBench.cpp)
target_link_libraries(phongd_bare_loop_bench PRIVATE phongd::renderer benchmark::benchmark PkgConfig::LIBPNG
                      phongd_warnings)

# "auto" against the cheapest fixed setting that meets the same budget, per
# catalogue scene (tests/budget) and budget: a markdown table.
# Run: build/bench/phongd_budget_bench [--repeats 7]
add_executable(phongd_budget_bench BudgetBench.cpp)
target_link_libraries(phongd_budget_bench PRIVATE phongd::renderer phongd_warnings)
target_compile_definitions(phongd_budget_bench PRIVATE PHONGD_BUDGET_DIR="${PROJECT_SOURCE_DIR}/tests/budget")

foreach(benchmark phongd_budget_bench phongd_render_bench phongd_worker_bench phongd_specialisation_bench phongd_bare_loop_bench)
  target_compile_definitions(${benchmark} PRIVATE PHONGD_TEXTBOOK_SCENE="${PROJECT_SOURCE_DIR}/docs/textbook-sphere.json")
endforeach()

# The cost estimate (plan/CostEstimate.cpp) against measured frames.
# Run: build/bench/phongd_cost_bench [--reference] scene.json ...
add_executable(phongd_cost_bench CostBench.cpp)
target_link_libraries(phongd_cost_bench PRIVATE phongd::renderer phongd_warnings)

# One large mesh parsed and rendered as inline JSON, .glb, .gltf and OBJ, each
# against the inline baseline (docs/scene-format.md, "Mesh files").
# Run: build/bench/phongd_mesh_file_bench [--repeats 7] [--backend egl|osmesa]
add_executable(phongd_mesh_file_bench MeshFileBench.cpp)
target_link_libraries(phongd_mesh_file_bench PRIVATE phongd::renderer phongd_warnings)
target_include_directories(phongd_mesh_file_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # the tests' file writers

# The same mesh read as inline JSON (nlohmann alone, and with its number arrays
# read ahead) and as a .glb, and a frame of a larger one planned, in CPU time,
# no GL drawn (docs/speed.md, "The mesh path").
# Run: build/bench/phongd_mesh_parse_bench [--repeats 11] [--stacks 95] [--plan-stacks 158]
add_executable(phongd_mesh_parse_bench MeshParseBench.cpp)
target_link_libraries(phongd_mesh_parse_bench PRIVATE phongd::renderer phongd_warnings)
target_include_directories(phongd_mesh_parse_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # the tests' file writers

# "auto" keeps its promise over seeded random scenes (tests/RandomScenes.h, the
# property test's generator), and auto's frame against the cheapest fixed setting.
# Run: build/bench/phongd_auto_promise_bench [--cases 3000] [--seed S] [--cost-scenes 50]
add_executable(phongd_auto_promise_bench AutoPromiseBench.cpp ${PROJECT_SOURCE_DIR}/tests/AutoPromiseCase.cpp
               ${PROJECT_SOURCE_DIR}/tests/RandomScenes.cpp)
target_link_libraries(phongd_auto_promise_bench PRIVATE phongd::renderer phongd_warnings)
target_include_directories(phongd_auto_promise_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The GL cost model's calibration frames (bench/cost_fit.py fits plan/GlCostConstants.h on them).
# Run: build/bench/phongd_cost_fit_bench [--scenes 40] [--seed S] [--repeats 5] > frames.jsonl
add_executable(phongd_cost_fit_bench CostFitBench.cpp ${PROJECT_SOURCE_DIR}/tests/RandomScenes.cpp)
target_link_libraries(phongd_cost_fit_bench PRIVATE phongd::renderer phongd_warnings)
target_include_directories(phongd_cost_fit_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The area-light term's calibration sweep over random scenes (bench/area_light_fit.py fits on it).
# Run: build/bench/phongd_area_light_sweep [--scenes 200] [--seed S] > sweep.jsonl
add_executable(phongd_area_light_sweep AreaLightSweep.cpp ${PROJECT_SOURCE_DIR}/tests/RandomScenes.cpp)
target_link_libraries(phongd_area_light_sweep PRIVATE phongd::renderer phongd_warnings)
target_include_directories(phongd_area_light_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests)
