# concord_render (docs/running.md, "Pictures"): a run's snapshots, strip and video from its log,
# with MuJoCo's offscreen renderer on a hidden GLFW window's OpenGL context; PNG through zlib.
find_package(ZLIB)
if(NOT ZLIB_FOUND)
  message(STATUS "concord_render: zlib not found (zlib1g-dev), not built: no pictures")
  return()
endif()
add_library(concord_pictures image.cpp scene_renderer.cpp render_run.cpp)
target_include_directories(concord_pictures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_pictures PUBLIC concord::lcmtypes Eigen3::Eigen
                      PRIVATE concord_analysis concord_config concord_control concord_rbd
                              concord::mujoco ZLIB::ZLIB)
if(GLFW_LIBRARY)
  target_compile_definitions(concord_pictures PRIVATE CONCORD_RENDER_HAVE_GLFW=1)
  target_link_libraries(concord_pictures PRIVATE ${GLFW_LIBRARY})
else()
  target_compile_definitions(concord_pictures PRIVATE CONCORD_RENDER_HAVE_GLFW=0)
  message(STATUS "concord_render: GLFW not found, it will report no OpenGL context")
endif()
concord_warnings(concord_pictures)

add_executable(concord_render render_main.cpp)
target_link_libraries(concord_render PRIVATE concord_pictures concord_cli)
concord_warnings(concord_render)
set_target_properties(concord_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
