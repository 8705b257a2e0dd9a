add_executable(bench_rbd bench_rbd.cpp)
target_link_libraries(bench_rbd PRIVATE concord_rbd benchmark::benchmark)
target_compile_definitions(bench_rbd PRIVATE CONCORD_MODELS_DIR="${CONCORD_MODELS_DIR}")
concord_warnings(bench_rbd)

add_executable(bench_ocp bench_ocp.cpp)
target_link_libraries(bench_ocp PRIVATE concord_ocp concord_admm concord_cli)
target_compile_definitions(bench_ocp PRIVATE CONCORD_CONFIG_DIR="${CONCORD_CONFIG_DIR}")
concord_warnings(bench_ocp)

add_executable(bench_pipeline bench_pipeline.cpp)
target_link_libraries(bench_pipeline PRIVATE concord_in_process concord_analysis concord_cli)
target_compile_definitions(bench_pipeline PRIVATE CONCORD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  CONCORD_BINARY_DIR="${PROJECT_BINARY_DIR}")
concord_warnings(bench_pipeline)

add_executable(bench_admm_convergence bench_admm_convergence.cpp)
target_link_libraries(bench_admm_convergence PRIVATE concord_ocp concord_admm concord_cli)
target_compile_definitions(bench_admm_convergence PRIVATE CONCORD_CONFIG_DIR="${CONCORD_CONFIG_DIR}")
concord_warnings(bench_admm_convergence)
