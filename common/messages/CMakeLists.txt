# The translation between common/control's Eigen data and the LCM message types.
add_library(concord_messages translate.cpp)
concord_export(concord_messages messages)
target_link_libraries(concord_messages PUBLIC concord_control concord::lcmtypes)
concord_warnings(concord_messages)
