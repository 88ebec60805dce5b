# sphFunctionObjects: the analyses sphFoam runs during a solve and
# postProcess (and every post-processing utility) runs on written times.
# The objects register themselves (RunTimeSelection.hpp) from static
# objects nothing else references, so consumers link the archive whole,
# through the interface target sphFunctionObjects.
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphFunctionObjectsArchive STATIC ${sources})
target_link_libraries(sphFunctionObjectsArchive PUBLIC sphPost sphVtkIO)
add_library(sphFunctionObjects INTERFACE)
target_link_libraries(sphFunctionObjects
    INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,sphFunctionObjectsArchive>")
