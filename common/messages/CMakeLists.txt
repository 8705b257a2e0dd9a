#The translation between common / control's Eigen data and the LCM message types.
add_library(concord_messages translate.cpp)
    target_include_directories(concord_messages PUBLIC ${PROJECT_SOURCE_DIR})
        target_link_libraries(concord_messages PUBLIC concord_control concord::lcmtypes)
            concord_warnings(concord_messages)
