# pga4d: PGA kernels for R(4,0,1): a CMake INTERFACE target for the headers pga4d.h, pga4d.hpp
# (written by `pgagen build pga4d.toml`, packages key "cmake").
#   add_subdirectory(path/to/pga4d)  or  find_package(pga4d) after installing,
#   then target_link_libraries(your_target PRIVATE pga4d::pga4d)
cmake_minimum_required(VERSION 3.14)
project(pga4d VERSION 0.1.0 LANGUAGES C)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(pga4d INTERFACE)
add_library(pga4d::pga4d ALIAS pga4d)
target_include_directories(pga4d INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pga4d INTERFACE c_std_99)
if(NOT MSVC)
    target_link_libraries(pga4d INTERFACE m)   # sqrt, sin, cos, atan2 of <math.h>
endif()

install(FILES pga4d.h pga4d.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS pga4d EXPORT pga4dTargets)
install(EXPORT pga4dTargets NAMESPACE pga4d::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pga4d
        FILE pga4dConfig.cmake)
write_basic_package_version_file(
    ${CMAKE_CURRENT_BINARY_DIR}/pga4dConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pga4dConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pga4d)
