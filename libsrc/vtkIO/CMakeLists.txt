# sphVtkIO: VTK XML output of particle clouds (vtkExport). The only library
# that links VTK, so nothing else pays for it. The periodic copies read
# the sector's sides with sphPhysics' periodic transforms.
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphVtkIO STATIC ${sources})
target_link_libraries(sphVtkIO PUBLIC sphCore sphPhysics PRIVATE ${VTK_LIBRARIES})
