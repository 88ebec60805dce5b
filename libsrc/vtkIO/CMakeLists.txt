# sphVtkIO: VTK XML output of particle clouds (vtkExport). The periodic
# copies read the sector's sides with sphPhysics' periodic transforms.
#
# Only the module sphVtpWriter links VTK, and writeCloudVtp loads it on
# its first file: sphFoam carries the vtkExport function object, but a
# solve that exports nothing does not load VTK. The module holds its own
# copies of the two core sources it needs, so it depends on nothing in
# the executable that loads it.
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/VtpWriter.cpp)
add_library(sphVtkIO STATIC ${sources})
target_link_libraries(sphVtkIO PUBLIC sphCore sphPhysics PRIVATE ${CMAKE_DL_LIBS})

add_library(sphVtpWriter MODULE VtpWriter.cpp
    ${PROJECT_SOURCE_DIR}/libsrc/core/error/error.cpp
    ${PROJECT_SOURCE_DIR}/libsrc/core/fields/ParticleCloud.cpp)
target_include_directories(sphVtpWriter PRIVATE ${PROJECT_SOURCE_DIR}/libsrc)
target_link_libraries(sphVtpWriter PRIVATE Eigen3::Eigen ${VTK_LIBRARIES})
set_target_properties(sphVtpWriter PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
    INSTALL_RPATH_USE_LINK_PATH ON)
add_dependencies(sphVtkIO sphVtpWriter)
