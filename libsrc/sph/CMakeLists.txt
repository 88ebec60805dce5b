# sphPhysics: the SPH method itself (kernels, neighbour search, the density
# corrector, forces, boundaries), built on sphCore.
#
# The boundary models register themselves from static objects in their own
# .cpp (RunTimeSelection.hpp), which nothing else references: from a plain
# static archive the linker would drop them. Consumers link the archive
# whole, through the interface target sphPhysics.
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphPhysicsArchive STATIC ${sources})
target_link_libraries(sphPhysicsArchive PUBLIC sphCore)
add_library(sphPhysics INTERFACE)
target_link_libraries(sphPhysics INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,sphPhysicsArchive>")
