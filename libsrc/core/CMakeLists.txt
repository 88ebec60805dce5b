# sphCore: dictionaries, particle fields, time folders, I/O, the
# applications' common face. No SPH physics here.
file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphCore STATIC ${sources} ${SPH_VERSION_CPP})
add_dependencies(sphCore sphVersion)
target_include_directories(sphCore PUBLIC ${PROJECT_SOURCE_DIR}/libsrc)
target_link_libraries(sphCore PUBLIC Eigen3::Eigen Boost::program_options OpenMP::OpenMP_CXX)
