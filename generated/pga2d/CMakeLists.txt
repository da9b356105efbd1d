# pga2d: PGA kernels for R(2,0,1): a CMake INTERFACE target for the headers pga2d.h, pga2d.hpp
# (written by `pgagen build pga2d.toml`, packages key "cmake").
#   add_subdirectory(path/to/pga2d)  or  find_package(pga2d) after installing,
#   then target_link_libraries(your_target PRIVATE pga2d::pga2d)
cmake_minimum_required(VERSION 3.14)
project(pga2d VERSION 0.1.0 LANGUAGES C)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(pga2d INTERFACE)
add_library(pga2d::pga2d ALIAS pga2d)
target_include_directories(pga2d INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pga2d INTERFACE c_std_99)
if(NOT MSVC)
    target_link_libraries(pga2d INTERFACE m)   # sqrt, sin, cos, atan2 of <math.h>
endif()

install(FILES pga2d.h pga2d.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pga2d EXPORT pga2dTargets)
install(EXPORT pga2dTargets NAMESPACE pga2d::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pga2d
        FILE pga2dConfig.cmake)
write_basic_package_version_file(
    ${CMAKE_CURRENT_BINARY_DIR}/pga2dConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pga2dConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pga2d)
