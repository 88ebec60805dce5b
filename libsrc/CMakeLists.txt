# One folder per library. Include paths are rooted here, so an include names
# its library: #include "core/dictionary/Dictionary.hpp".
add_subdirectory(core)
add_subdirectory(setup)
add_subdirectory(sph)
add_subdirectory(vtkIO)
add_subdirectory(post)
add_subdirectory(functionObjects)
add_subdirectory(calibration)
