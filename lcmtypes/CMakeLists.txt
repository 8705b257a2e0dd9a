# Every message of the concord package. Generated code goes to ${CMAKE_BINARY_DIR}/lcmtypes only.
file(GLOB CONCORD_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
concord_lcm_types(concord_lcmtypes ${CONCORD_LCM_FILES})
concord_export(concord_lcmtypes lcmtypes NO_HEADERS)
