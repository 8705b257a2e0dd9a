add_subdirectory(rbd)
add_subdirectory(lcm)
add_subdirectory(platform)
