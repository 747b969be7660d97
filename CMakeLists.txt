cmake_minimum_required(VERSION 3.22)
project(lipwalk VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LIPWALK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LIPWALK_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(LIPWALK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIPWALK_PYTHON "Build the Python module lipwalk (python/) when pybind11 is found" ON)
if(LIPWALK_SANITIZE AND LIPWALK_PYTHON)
  # An ASan-built extension cannot be loaded into Debian's (uninstrumented) python3.
  message(STATUS "lipwalk: LIPWALK_SANITIZE is on: not building the Python module")
  set(LIPWALK_PYTHON OFF)
endif()
if(LIPWALK_PYTHON)
  # The stage libraries are linked into the module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

if(LIPWALK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(glfw3 3.3 REQUIRED)  # the OpenGL context of the video renderer and the viewer


# The library: one static library per pipeline stage (src/<stage>/), linked in the order of the
# pipeline so that a stage can only use the stages upstream of it. lipwalk_core is all of them.
function(lipwalk_stage stage)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${stage}/*.cc")
  list(FILTER sources EXCLUDE REGEX ".*/main\\.cc$")
  set(target lipwalk_${stage})
  if(sources)
    add_library(${target} STATIC ${sources})
    set(scope PUBLIC)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  else()  # a header-only stage
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(${target} ${scope} "${CMAKE_CURRENT_SOURCE_DIR}/src")
  target_compile_definitions(${target} ${scope} EIGEN_MPL2_ONLY)
  target_link_libraries(${target} ${scope} Eigen3::Eigen ${ARG_DEPS})
endfunction()

lipwalk_stage(common DEPS nlohmann_json::nlohmann_json)
# The source tree, the data folder of a binary run from the build tree (src/common/data_dir.cc);
# defined on that one file so that every other object is the same whatever the checkout's path.
set_source_files_properties(src/common/data_dir.cc PROPERTIES
  COMPILE_DEFINITIONS "LIPWALK_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\"")
lipwalk_stage(lip DEPS lipwalk_common)
lipwalk_stage(adaptation DEPS lipwalk_lip)
lipwalk_stage(qp DEPS lipwalk_common)
lipwalk_stage(robot DEPS lipwalk_common mujoco::mujoco)
lipwalk_stage(trajectory DEPS lipwalk_common)
lipwalk_stage(ik DEPS lipwalk_robot lipwalk_qp)
lipwalk_stage(config DEPS lipwalk_common yaml-cpp)
lipwalk_stage(estimation DEPS lipwalk_robot)
lipwalk_stage(control DEPS lipwalk_lip lipwalk_adaptation lipwalk_ik lipwalk_trajectory lipwalk_config
  lipwalk_estimation)
lipwalk_stage(sim DEPS lipwalk_control lipwalk_robot lipwalk_config)
lipwalk_stage(render DEPS lipwalk_sim glfw)

# The low-level API under the hardware backend (src/hardware/llapi_robot.cc): Agility's C library
# when given its folder (lowlevelapi.h/.c and libartl/*.c, with Debian's libzstd in place of the
# bundled zstd), else lipwalk's own stand-in of the same functions over the MuJoCo simulation of
# Digit v3 (src/hardware/llapi_standin), so that the same backend is built and tested in CI.
set(LIPWALK_LLAPI_DIR "" CACHE PATH
  "Agility's llapi folder (lowlevelapi.h, lowlevelapi.c, libartl/); empty: the MuJoCo stand-in")
if(LIPWALK_LLAPI_DIR)
  if(NOT EXISTS "${LIPWALK_LLAPI_DIR}/lowlevelapi.h" OR NOT EXISTS "${LIPWALK_LLAPI_DIR}/lowlevelapi.c")
    message(FATAL_ERROR "LIPWALK_LLAPI_DIR '${LIPWALK_LLAPI_DIR}': no lowlevelapi.h and lowlevelapi.c there")
  endif()
  enable_language(C)
  file(GLOB llapi_artl_sources "${LIPWALK_LLAPI_DIR}/libartl/*.c")
  if(NOT llapi_artl_sources)
    message(FATAL_ERROR "LIPWALK_LLAPI_DIR '${LIPWALK_LLAPI_DIR}': no libartl/*.c")
  endif()
  find_path(ZSTD_INCLUDE_DIR zstd.h)
  find_library(ZSTD_LIBRARY zstd)
  if(NOT ZSTD_INCLUDE_DIR OR NOT ZSTD_LIBRARY)
    message(FATAL_ERROR "libartl needs zstd: install Debian's libzstd-dev (scripts/install-deps.sh)")
  endif()
  add_library(lipwalk_llapi STATIC "${LIPWALK_LLAPI_DIR}/lowlevelapi.c" ${llapi_artl_sources})
  set_target_properties(lipwalk_llapi PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(lipwalk_llapi PRIVATE -O2)
  target_compile_definitions(lipwalk_llapi PRIVATE USE_SYSTEM_ZSTD=1)
  target_include_directories(lipwalk_llapi PUBLIC "${LIPWALK_LLAPI_DIR}"
    PRIVATE "${LIPWALK_LLAPI_DIR}/libartl" "${ZSTD_INCLUDE_DIR}")
  target_link_libraries(lipwalk_llapi PUBLIC ${ZSTD_LIBRARY})
  set(LIPWALK_LLAPI_STANDIN OFF)
  message(STATUS "lipwalk: hardware backend over Agility's LLAPI in ${LIPWALK_LLAPI_DIR}")
else()
  add_library(lipwalk_llapi STATIC src/hardware/llapi_standin/lowlevelapi.cc)
  target_compile_options(lipwalk_llapi PRIVATE -Wall -Wextra -Wpedantic)
  target_include_directories(lipwalk_llapi PUBLIC
    "${CMAKE_CURRENT_SOURCE_DIR}/src/hardware/llapi_standin" "${CMAKE_CURRENT_SOURCE_DIR}/src")
  target_compile_definitions(lipwalk_llapi PUBLIC LIPWALK_LLAPI_STANDIN=1)
  target_link_libraries(lipwalk_llapi PUBLIC lipwalk_sim)
  set(LIPWALK_LLAPI_STANDIN ON)
endif()
lipwalk_stage(hardware DEPS lipwalk_control lipwalk_config lipwalk_llapi)
lipwalk_stage(app DEPS lipwalk_sim lipwalk_render lipwalk_hardware CLI11::CLI11)

add_library(lipwalk_core INTERFACE)
target_link_libraries(lipwalk_core INTERFACE lipwalk_app)

add_executable(lipwalk src/app/main.cc)
target_link_libraries(lipwalk PRIVATE lipwalk_core)
target_compile_options(lipwalk PRIVATE -Wall -Wextra -Wpedantic)

# `cmake --install build --prefix P`: the binary in P/bin, its data in P/share/lipwalk. Fixed
# relative paths, not GNUInstallDirs: src/common/data_dir.cc finds the data at
# <exe dir>/../share/lipwalk. Only the binary and the data; the static libraries are internal.
install(TARGETS lipwalk RUNTIME DESTINATION bin)
install(DIRECTORY models configs scripts DESTINATION share/lipwalk
  USE_SOURCE_PERMISSIONS PATTERN "__pycache__" EXCLUDE)

if(LIPWALK_PYTHON)
  add_subdirectory(python)
endif()

if(LIPWALK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(LIPWALK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
