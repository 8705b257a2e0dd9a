# A program outside concord, built against its installed package: find_package(concord) and the
# concord:: targets, nothing of the source tree (test_install_consumer.sh installs the build tree
# into a temporary prefix and builds this against it; docs/install.md).
cmake_minimum_required(VERSION 3.25)
project(concord_consumer LANGUAGES CXX)

find_package(concord 0.1 REQUIRED)
message(STATUS "concord ${concord_VERSION}: data ${concord_DATA_DIR}, -march=native ${concord_NATIVE}")

add_executable(concord_consumer consumer.cpp)
target_link_libraries(concord_consumer PRIVATE concord::paths concord::config concord::rbd
                      concord::ocp concord::messages concord::lcmtypes)
