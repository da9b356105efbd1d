# pga5d: PGA kernels for R(5,0,1): a CMake INTERFACE target for the headers pga5d.h, pga5d.hpp
# (written by `pgagen build pga5d.toml`, packages key "cmake").
#   add_subdirectory(path/to/pga5d)  or  find_package(pga5d) after installing,
#   then target_link_libraries(your_target PRIVATE pga5d::pga5d)
cmake_minimum_required(VERSION 3.14)
project(pga5d VERSION 0.1.0 LANGUAGES C)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(pga5d INTERFACE)
add_library(pga5d::pga5d ALIAS pga5d)
target_include_directories(pga5d INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pga5d INTERFACE c_std_99)
if(NOT MSVC)
    target_link_libraries(pga5d INTERFACE m)   # sqrt, sin, cos, atan2 of <math.h>
endif()

install(FILES pga5d.h pga5d.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pga5d EXPORT pga5dTargets)
install(EXPORT pga5dTargets NAMESPACE pga5d::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pga5d
        FILE pga5dConfig.cmake)
write_basic_package_version_file(
    ${CMAKE_CURRENT_BINARY_DIR}/pga5dConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pga5dConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pga5d)
