add_subdirectory(pipeline)
add_subdirectory(sim)
add_subdirectory(phantoms)
add_subdirectory(tools)
