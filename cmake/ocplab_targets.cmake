# How every ocplab library is declared, installed and exported.
#
# Headers are included as "ocplab/<folder>/<file>.h" from the build tree and from an install
# alike: the build tree gets include/ocplab/<folder> as a link to the source folder, and the
# install copies the headers to <prefix>/include/ocplab/<folder>.

set(ocplab_build_include ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${ocplab_build_include}/ocplab)
foreach(folder core transcriptions solvers problems solve runs benchmarks papers app)
  if(NOT EXISTS ${ocplab_build_include}/ocplab/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${ocplab_build_include}/ocplab/${folder}
         SYMBOLIC)
  endif()
endforeach()

# Warnings (dependencies are SYSTEM headers) and, with OCPLAB_SANITIZE, the sanitizers.
function(ocplab_compile_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(OCPLAB_SANITIZE)
    # AddressSanitizer, and UBSan's arithmetic, conversion and control-flow checks; a finding
    # of either ends the program, so that a test fails on it.  UBSan's checks on every memory
    # access (null, alignment, object-size, pointer-overflow, vptr, nonnull attributes) are
    # left out: on this template-heavy code they make objects about eight times larger and
    # double the compile time (core/finite_difference.cc: 99 s against 56 s, measured side
    # by side), and a null, out-of-object or freed access is what AddressSanitizer reports.
    # With the instrumentation at -O1, GCC 12's -Wmaybe-uninitialized reports variables
    # inside libstdc++'s std::regex that are initialised (not in the Release build).
    set(sanitizers -fsanitize=address,undefined
                   -fno-sanitize=null,alignment,object-size,pointer-overflow,vptr,nonnull-attribute,returns-nonnull-attribute
                   -fno-sanitize-recover=all)
    target_compile_options(${target} PRIVATE ${sanitizers} -fno-omit-frame-pointer
                                             -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE ${sanitizers})
  endif()
endfunction()

# With OCPLAB_UNITY_BUILD, a library or test executable compiles its files four to a
# translation unit, which parses the headers they share (Eigen, Ceres' Jet, the model
# templates, Catch2) once for the four: the core, transcriptions and solve tests took 100 s
# of CPU instead of 166 s.  Names in the unnamed namespaces of the four files must differ.
function(ocplab_unity_build target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${OCPLAB_UNITY_BUILD}
                                             UNITY_BUILD_BATCH_SIZE 4)
endfunction()

# ocplab_library(NAME SOURCES ... [PUBLIC deps...] [PRIVATE deps...]): the library
# ocplab_NAME, exported and aliased as ocplab::NAME, its headers installed.
function(ocplab_library name)
  cmake_parse_arguments(arg "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(ocplab_${name} ${arg_SOURCES})
  add_library(ocplab::${name} ALIAS ocplab_${name})
  set_target_properties(ocplab_${name} PROPERTIES EXPORT_NAME ${name} VERSION ${PROJECT_VERSION}
                        SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  # C++20 is a usage requirement: the headers use concepts and std::span.
  target_compile_features(ocplab_${name} PUBLIC cxx_std_20)
  target_include_directories(ocplab_${name} PUBLIC
    $<BUILD_INTERFACE:${ocplab_build_include}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(ocplab_${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  ocplab_compile_options(ocplab_${name})
  ocplab_unity_build(ocplab_${name})
  install(TARGETS ocplab_${name} EXPORT ocplabTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# ocplab_install_headers([INTERNAL file.h ...]): installs the headers of the current source
# folder (not its subfolders) under include/ocplab/<its path from the project root>, but for
# the INTERNAL ones: the library's own pieces, which no installed header includes.  The
# installed headers are the public API (docs/api.md lists them; the install test checks that
# each includes installed headers only and that the page names exactly them).
function(ocplab_install_headers)
  cmake_parse_arguments(arg "" "" "INTERNAL" ${ARGN})
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  foreach(internal ${arg_INTERNAL})
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${internal})
      message(FATAL_ERROR "ocplab_install_headers: no internal header ${folder}/${internal}")
    endif()
    list(REMOVE_ITEM headers ${CMAKE_CURRENT_SOURCE_DIR}/${internal})
  endforeach()
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ocplab/${folder})
endfunction()

# ocplabConfig.cmake, its version file and the exported targets (namespace ocplab::).
function(ocplab_install_package)
  include(CMakePackageConfigHelpers)
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ocplab)
  install(EXPORT ocplabTargets NAMESPACE ocplab:: DESTINATION ${config_dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ocplabConfig.cmake.in
    ${PROJECT_BINARY_DIR}/ocplabConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/ocplabConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/ocplabConfig.cmake
                ${PROJECT_BINARY_DIR}/ocplabConfigVersion.cmake DESTINATION ${config_dir})
endfunction()
