cmake_minimum_required(VERSION 3.25)
project(crossroads VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(CROSSROADS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CROSSROADS_TESTS "Build the test suite" ON)
option(CROSSROADS_FUZZ "Build the libFuzzer targets in fuzz/ (clang; make fuzz)" OFF)

option(CROSSROADS_WERROR "Developer build: warnings are errors" OFF)
option(CROSSROADS_HEADER_CHECK "Add the target header_check: every lib/ header compiles on its own" OFF)

# -Wrestrict: GCC 12 false positives inside std::string (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(CROSSROADS_WERROR)
  add_compile_options(-Werror)
endif()
if(CROSSROADS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CROSSROADS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CROSSROADS_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  # Every library is instrumented for coverage and checked by ASan+UBSan, and libstdc++ checks
  # container indices; only the fuzz executables link libFuzzer's main (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Debian 12 packages only (scripts/install-deps.sh installs them).
find_package(PROJ CONFIG REQUIRED)
find_package(GDAL CONFIG REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
find_package(pugixml CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Threads REQUIRED)
# libtorch (Debian's libtorch-dev) is optional: with it lib/qnet, `train` and eval's torch:
# policies are built; without it everything else is (-DCROSSROADS_WITH_TORCH=OFF skips it).
# Not in the sanitizer and fuzzing builds: Debian's libtorch is not instrumented.
option(CROSSROADS_WITH_TORCH "build lib/qnet and train when libtorch is installed" ON)
if(CROSSROADS_WITH_TORCH AND NOT CROSSROADS_SANITIZE AND NOT CROSSROADS_FUZZ)
  find_package(Torch QUIET)
endif()
find_path(FCCP_INCLUDE_DIR libfccp/csv.h REQUIRED)
# libsumo ships no pkg-config or CMake package file.
find_path(LIBSUMO_INCLUDE_DIR libsumo/libsumo.h REQUIRED)
find_library(LIBSUMO_LIBRARY sumocpp REQUIRED)
add_library(libsumo::sumocpp UNKNOWN IMPORTED)
set_target_properties(libsumo::sumocpp PROPERTIES
  IMPORTED_LOCATION ${LIBSUMO_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${LIBSUMO_INCLUDE_DIR})
add_library(fccp::fccp INTERFACE IMPORTED)
set_target_properties(fccp::fccp PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES ${FCCP_INCLUDE_DIR}
  INTERFACE_LINK_LIBRARIES Threads::Threads)
if(CROSSROADS_FUZZ)
  # fccp prefetches each block on a new thread; per fuzz input that is a thread start and join,
  # a few runs a second on a loaded machine instead of thousands. The parsing is the same code.
  set_property(TARGET fccp::fccp APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS CSV_IO_NO_THREAD)
endif()

include(cmake/crossroads.cmake)

add_subdirectory(lib)
add_subdirectory(tools)
if(CROSSROADS_HEADER_CHECK)
  # One translation unit per header that includes only it, compiled with the libraries' include
  # paths: a header that needs something it does not include fails here (make header-check).
  file(GLOB_RECURSE crossroads_headers RELATIVE ${PROJECT_SOURCE_DIR}/lib ${PROJECT_SOURCE_DIR}/lib/*.hpp)
  if(NOT TARGET crossroads_qnet)
    list(FILTER crossroads_headers EXCLUDE REGEX "^qnet/")  # libtorch's headers are not there
  endif()
  set(header_units "")
  foreach(header IN LISTS crossroads_headers)
    string(MAKE_C_IDENTIFIER ${header} unit)
    set(unit_file ${CMAKE_BINARY_DIR}/header_check/${unit}.cpp)
    file(CONFIGURE OUTPUT ${unit_file} CONTENT "#include \"${header}\"\n")
    list(APPEND header_units ${unit_file})
  endforeach()
  add_library(header_check OBJECT EXCLUDE_FROM_ALL ${header_units})
  target_link_libraries(header_check PRIVATE crossroads_reconstruct crossroads_eval crossroads_mix
                        crossroads_experiments crossroads_learn $<TARGET_NAME_IF_EXISTS:crossroads_qnet>)
endif()
if(CROSSROADS_FUZZ)
  add_subdirectory(fuzz)
endif()
if(CROSSROADS_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
