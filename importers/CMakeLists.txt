add_subdirectory(openscad)
add_subdirectory(native)
add_subdirectory(freecad)
