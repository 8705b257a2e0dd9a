# concord_lcm_util: what every process needs around LCM (channel names, URL, message checks). It knows
# the message types but not the processes; the processes' logic libraries do not link it.
add_library(concord_lcm_util
  src/decode_guard.cpp
  src/lcm_url.cpp
  src/message_filter.cpp
  src/validate.cpp)
add_library(concord::lcm_util ALIAS concord_lcm_util)
concord_export(concord_lcm_util lcm_util INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(concord_lcm_util PUBLIC concord::lcmtypes concord::lcm PRIVATE concord_control)
concord_warnings(concord_lcm_util)
