# pga3d: PGA kernels for R(3,0,1): a CMake INTERFACE target for the headers pga3d.h, pga3d.hpp
# (written by `pgagen build pga3d.toml`, packages key "cmake").
#   add_subdirectory(path/to/pga3d)  or  find_package(pga3d) after installing,
#   then target_link_libraries(your_target PRIVATE pga3d::pga3d)
cmake_minimum_required(VERSION 3.14)
project(pga3d VERSION 0.1.0 LANGUAGES C)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(pga3d INTERFACE)
add_library(pga3d::pga3d ALIAS pga3d)
target_include_directories(pga3d INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pga3d INTERFACE c_std_99)
if(NOT MSVC)
    target_link_libraries(pga3d INTERFACE m)   # sqrt, sin, cos, atan2 of <math.h>
endif()

install(FILES pga3d.h pga3d.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pga3d EXPORT pga3dTargets)
install(EXPORT pga3dTargets NAMESPACE pga3d::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pga3d
        FILE pga3dConfig.cmake)
write_basic_package_version_file(
    ${CMAKE_CURRENT_BINARY_DIR}/pga3dConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pga3dConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pga3d)
