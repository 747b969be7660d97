find_package(GTest REQUIRED)
include(GoogleTest)

# ALGLIB is a test-only dependency: the independent oracle for our QP solver.
find_package(ALGLIB REQUIRED)
add_library(alglib_oracle INTERFACE)
target_include_directories(alglib_oracle INTERFACE ${ALGLIB_INCLUDE_DIRS})
target_link_libraries(alglib_oracle INTERFACE ${ALGLIB_LIB})

# One test executable per pipeline stage: tests/<stage>/*_test.cc mirror src/<stage>/ and link
# only that stage's library (and what it depends on).
file(GLOB test_stages LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(stage ${test_stages})
  if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${stage}")
    file(GLOB stage_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cc")
    if(stage STREQUAL "hardware" AND NOT LIPWALK_LLAPI_STANDIN)
      # They drive the MuJoCo stand-in through its own hooks; a build against Agility's library
      # has a robot (or Agility's simulator) instead.
      set(stage_sources "")
    endif()
    if(stage_sources)
      set(target test_${stage})
      add_executable(${target} ${stage_sources})
      target_link_libraries(${target} PRIVATE lipwalk_${stage} GTest::gtest GTest::gtest_main)
      if(stage STREQUAL "qp")
        target_link_libraries(${target} PRIVATE alglib_oracle)
      endif()
      if(stage STREQUAL "app" OR stage STREQUAL "render")
        # Command-line tests run the real binary (render: `lipwalk video` and `lipwalk view`).
        add_dependencies(${target} lipwalk)
        target_compile_definitions(${target} PRIVATE LIPWALK_BINARY="$<TARGET_FILE:lipwalk>")
      endif()
      if(stage STREQUAL "app")
        # tests/app/install_test.cc runs `cmake --install` of this build into a temporary prefix.
        target_compile_definitions(${target} PRIVATE LIPWALK_BUILD_DIR="${CMAKE_BINARY_DIR}"
          LIPWALK_CMAKE_COMMAND="${CMAKE_COMMAND}")
      endif()
      gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
    endif()
  endif()
endforeach()

# The Python package's tests (tests/python, pytest with Debian's /usr/bin/python3), one ctest
# per file so that ctest -j runs them side by side. Not in sanitizer builds (no module there).
if(TARGET _lipwalk)
  file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py")
  foreach(test_file ${python_tests})
    get_filename_component(test_name "${test_file}" NAME_WE)
    add_test(NAME python.${test_name}
      COMMAND ${LIPWALK_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider "${test_file}"
      WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/python")
    set_tests_properties(python.${test_name} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LIPWALK_BINARY=$<TARGET_FILE:lipwalk>;\
LIPWALK_BUILD_DIR=${CMAKE_BINARY_DIR};LIPWALK_CMAKE_COMMAND=${CMAKE_COMMAND};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
