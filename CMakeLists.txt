cmake_minimum_required(VERSION 3.25)
project(quadevo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(QUADEVO_BUILD_TESTS "Build the test suite" ON)
option(QUADEVO_BUILD_BENCH "Build the micro-benchmarks" ON)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(mujoco REQUIRED)  # Debian libmujoco-dev 2.2
# Debian's mujoco target lists /usr/include/libqhull_r/, which its headers do
# not need and which is absent unless libqhull-dev is installed; CMake refuses
# a non-existent include path, so drop it.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _mujoco_includes EXCLUDE REGEX "libqhull_r")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_includes}")
find_package(Threads REQUIRED)
find_package(Pagmo REQUIRED)  # Debian libpagmo-dev: CMA-ES (docs/optimisers.md)
# MPI (Debian libopenmpi-dev) for --evaluator mpi (docs/distributed.md). Optional:
# without it quadevo builds and runs the same, and --evaluator mpi says so.
option(QUADEVO_MPI "Build the MPI evaluator when MPI is found" ON)
if(QUADEVO_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, from C++
  find_package(MPI COMPONENTS CXX)
endif()

# -DQUADEVO_SANITIZE=address,undefined: every target with those sanitizers,
# and any finding stops the program (docs/reliability.md). .ci/run runs the
# whole suite so after the Release one.
set(QUADEVO_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
if(QUADEVO_SANITIZE)
  add_compile_options(-fsanitize=${QUADEVO_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${QUADEVO_SANITIZE})
endif()

# The Python package quadevo (docs/python.md), made with pybind11 from the same
# libraries as the CLI: ON builds it when pybind11 and Python 3's headers are
# found (Debian pybind11-dev, python3-dev; scripts/setup.sh installs them), and
# says so when they are not. Never with sanitizers: an ASan extension does not
# load into a python started without the ASan runtime. Debian's python3 by
# default, not one a version manager puts first on PATH.
option(QUADEVO_PYTHON "Build the Python package quadevo when pybind11 and Python 3's headers are found" ON)
set(QUADEVO_PYTHON_BUILD OFF)
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 interpreter of the Python package and the script tests")
endif()
if(QUADEVO_PYTHON AND NOT QUADEVO_SANITIZE AND NOT QUADEVO_FUZZ)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_Development.Module_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_Development.Module_FOUND AND pybind11_FOUND)
    set(QUADEVO_PYTHON_BUILD ON)
    # The libraries go into the extension module, a shared object.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "quadevo: not building the Python package (needs pybind11-dev and python3-dev)")
  endif()
endif()

# -DQUADEVO_FUZZ=ON (clang only): the libFuzzer targets fuzz_* (fuzz/,
# scripts/fuzz.sh); give -DQUADEVO_SANITIZE=address,undefined with it.
option(QUADEVO_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(QUADEVO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "QUADEVO_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(QUADEVO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# One static library per folder: each is one idea, and a module only sees
# the modules it links (body, core <- cpg <- genome <- sim/eval <- config <- bp,
# adapt <- report, deploy <- cli; rundir, the run directory's files and their
# formats, sits on config and under bp, report and adapt; report and study
# replay the adaptive-loop episodes of adapt/entry_episode.hpp; simulate, the
# one episode of `quadevo simulate` and of the Python package, on bp and adapt).
function(quadevo_module name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
  if(NOT srcs)  # a module that is all headers so far
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(${name} INTERFACE ${ARGN})
    return()
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${QUADEVO_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

configure_file(src/core/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.hpp)

quadevo_module(quadevo_core core nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_include_directories(quadevo_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
quadevo_module(quadevo_body body)
quadevo_module(quadevo_cpg cpg quadevo_core quadevo_body)
quadevo_module(quadevo_genome genome quadevo_cpg)
quadevo_module(quadevo_sim sim quadevo_core quadevo_body PkgConfig::ODE mujoco::mujoco)
quadevo_module(quadevo_eval eval quadevo_body quadevo_genome quadevo_sim)
quadevo_module(quadevo_config config quadevo_eval)
quadevo_module(quadevo_rundir rundir quadevo_config)
quadevo_module(quadevo_bp bp quadevo_config quadevo_rundir Threads::Threads Pagmo::pagmo)
quadevo_module(quadevo_report report quadevo_config quadevo_rundir quadevo_adapt)
quadevo_module(quadevo_adapt adapt quadevo_config quadevo_rundir)
quadevo_module(quadevo_deploy deploy quadevo_body quadevo_eval)
# `quadevo adapt tune`: the adaptive controller's settings searched by CMA-ES.
quadevo_module(quadevo_tune tune quadevo_adapt quadevo_bp)
# `quadevo bench`, the measuring tool (its micro-benchmarks are bench/, target quadevo_bench).
quadevo_module(quadevo_benchmark bench quadevo_bp)
quadevo_module(quadevo_study study quadevo_report quadevo_bp quadevo_adapt quadevo_deploy)
quadevo_module(quadevo_distributed distributed quadevo_bp)
# `quadevo simulate`'s episode, shared by the CLI and the Python package.
quadevo_module(quadevo_simulate simulate quadevo_bp quadevo_adapt)
if(MPI_CXX_FOUND)
  target_link_libraries(quadevo_distributed PUBLIC MPI::MPI_CXX)
  target_compile_definitions(quadevo_distributed PUBLIC QUADEVO_HAVE_MPI=1 OMPI_SKIP_MPICXX=1)
  find_program(QUADEVO_MPIEXEC NAMES mpirun mpiexec)
else()
  target_compile_definitions(quadevo_distributed PUBLIC QUADEVO_HAVE_MPI=0)
endif()

file(GLOB cli_srcs CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(quadevo ${cli_srcs})
target_compile_options(quadevo PRIVATE ${QUADEVO_WARNINGS})
target_link_libraries(quadevo PRIVATE quadevo_simulate quadevo_bp quadevo_benchmark quadevo_report quadevo_adapt quadevo_tune quadevo_deploy quadevo_study quadevo_distributed CLI11::CLI11)
target_compile_definitions(quadevo PRIVATE QUADEVO_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# `cmake --install build --prefix P`: P/bin/quadevo and what it reads at run
# time, P/share/quadevo (the viewer and its three.js, found beside the binary;
# the configs, robots and the shipped library, for users to start from).
include(GNUInstallDirs)
install(TARGETS quadevo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES viewer/replay.js viewer/package.json DESTINATION ${CMAKE_INSTALL_DATADIR}/quadevo/viewer)
install(DIRECTORY viewer/node_modules/three/build DESTINATION ${CMAKE_INSTALL_DATADIR}/quadevo/viewer/node_modules/three
        OPTIONAL FILES_MATCHING PATTERN "*.js")
install(FILES viewer/node_modules/three/package.json DESTINATION ${CMAKE_INSTALL_DATADIR}/quadevo/viewer/node_modules/three
        OPTIONAL)
install(DIRECTORY configs robots DESTINATION ${CMAKE_INSTALL_DATADIR}/quadevo)

# The Python package: build-dir/python/quadevo (PYTHONPATH=build-dir/python), and
# `cmake --install` puts it in P/lib/python3.11/dist-packages/quadevo (for
# Debian's python3 3.11), which that python3 reads for P = /usr/local; any
# other P goes on PYTHONPATH.
if(QUADEVO_PYTHON_BUILD)
  set(QUADEVO_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
      CACHE STRING "Where under the prefix the Python package goes")
  set(python_pkg ${CMAKE_BINARY_DIR}/python/quadevo)
  file(GLOB python_srcs CONFIGURE_DEPENDS python/src/*.cpp)
  # NO_EXTRAS: no link-time optimisation of the module, whose episodes are the
  # libraries' code as the CLI links it.
  pybind11_add_module(_quadevo MODULE NO_EXTRAS ${python_srcs})
  target_compile_options(_quadevo PRIVATE ${QUADEVO_WARNINGS})
  target_link_libraries(_quadevo PRIVATE quadevo_simulate quadevo_study quadevo_report quadevo_bp quadevo_adapt)
  set_target_properties(_quadevo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${python_pkg})
  file(GLOB python_files CONFIGURE_DEPENDS python/quadevo/*.py)
  foreach(f ${python_files})
    get_filename_component(name ${f} NAME)
    configure_file(${f} ${python_pkg}/${name} COPYONLY)
  endforeach()
  install(TARGETS _quadevo LIBRARY DESTINATION ${QUADEVO_PYTHON_INSTALL_DIR}/quadevo)
  install(FILES ${python_files} DESTINATION ${QUADEVO_PYTHON_INSTALL_DIR}/quadevo)
endif()

# Measuring tools that are not part of the CLI (docs/robot.md#slopes).
option(QUADEVO_BUILD_TOOLS "Build the measuring tools in tools/ (quadevo_climb_probe)" OFF)
if(QUADEVO_BUILD_TOOLS)
  add_executable(quadevo_climb_probe tools/climb_probe.cpp)
  target_compile_options(quadevo_climb_probe PRIVATE ${QUADEVO_WARNINGS})
  target_link_libraries(quadevo_climb_probe PRIVATE quadevo_eval)
endif()

if(QUADEVO_BUILD_TESTS)
  enable_testing()
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One test binary per module, so that a module's tests build without the rest.
  # Each build's tests get their own temporary folder, so that two builds' suites
  # (a worktree, a sanitizer build) running at once never share a scratch path.
  set(QUADEVO_TEST_ENV "TMPDIR=${CMAKE_BINARY_DIR}/test-tmp")
  set(QUADEVO_TEST_TIMEOUT 300)
  if(QUADEVO_SANITIZE)
    # Every finding fails its test; leaks that are ODE's or MuJoCo's own are
    # suppressed, one reason a line (scripts/lsan.supp). Episodes run about 3x
    # slower under ASan.
    list(APPEND QUADEVO_TEST_ENV
         "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1"
         "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/scripts/lsan.supp:print_suppressions=0"
         "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
    set(QUADEVO_TEST_TIMEOUT 900)
  endif()
  foreach(mod core body cpg genome sim eval config rundir bp report adapt tune deploy study cli docs)
    file(GLOB tsrcs CONFIGURE_DEPENDS tests/${mod}/*.cpp)
    if(tsrcs)
      # tests/common: the one counting allocator (operator new) and the CI rule for skips.
      add_executable(test_${mod} ${tsrcs} tests/common/counting_allocator.cpp)
      if(mod STREQUAL "cli")
        target_link_libraries(test_${mod} PRIVATE quadevo_bp)
        target_compile_definitions(test_${mod} PRIVATE QUADEVO_BINARY="$<TARGET_FILE:quadevo>")
        add_dependencies(test_${mod} quadevo)
      elseif(mod STREQUAL "report")  # report tests also run the CLI and headless Chromium, on runs they evolve
        target_link_libraries(test_${mod} PRIVATE quadevo_report quadevo_bp)
        target_compile_definitions(test_${mod} PRIVATE QUADEVO_BINARY="$<TARGET_FILE:quadevo>")
        add_dependencies(test_${mod} quadevo)
      elseif(mod STREQUAL "deploy")  # deploy tests compile the exported header with the system's C compiler
        target_link_libraries(test_${mod} PRIVATE quadevo_deploy quadevo_config)
        target_compile_definitions(test_${mod} PRIVATE QUADEVO_BINARY="$<TARGET_FILE:quadevo>")
        add_dependencies(test_${mod} quadevo)
      elseif(mod STREQUAL "study")  # study tests also run the CLI (kill and resume)
        target_link_libraries(test_${mod} PRIVATE quadevo_study)
        target_compile_definitions(test_${mod} PRIVATE QUADEVO_BINARY="$<TARGET_FILE:quadevo>")
        add_dependencies(test_${mod} quadevo)
      elseif(mod STREQUAL "docs")  # the committed results: golden replay (adaptive-loop runs too), summaries
        target_link_libraries(test_${mod} PRIVATE quadevo_study quadevo_bp quadevo_adapt)
        target_compile_definitions(test_${mod} PRIVATE QUADEVO_BINARY="$<TARGET_FILE:quadevo>")
        add_dependencies(test_${mod} quadevo)
      elseif(mod STREQUAL "cpg")  # cpg tests build networks from genomes
        target_link_libraries(test_${mod} PRIVATE quadevo_genome)
      else()
        target_link_libraries(test_${mod} PRIVATE quadevo_${mod})
      endif()
      target_link_libraries(test_${mod} PRIVATE GTest::gtest_main Threads::Threads)
      target_include_directories(test_${mod} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
      target_compile_definitions(test_${mod} PRIVATE QUADEVO_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
      gtest_discover_tests(test_${mod} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${QUADEVO_TEST_TIMEOUT}
                           ENVIRONMENT "${QUADEVO_TEST_ENV}")
    endif()
  endforeach()
endif()

# The installed binary, from outside the checkout (tests/install). The quick
# preset's evolution runs too where there is no sanitizer (it is minutes under one).
if(QUADEVO_BUILD_TESTS)
  set(install_args ${CMAKE_BINARY_DIR})
  if(NOT QUADEVO_SANITIZE)
    list(APPEND install_args --preset-too)
  endif()
  add_test(NAME install_and_run_elsewhere COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/install_and_run.sh ${install_args})
  set_tests_properties(install_and_run_elsewhere PROPERTIES TIMEOUT ${QUADEVO_TEST_TIMEOUT} SKIP_RETURN_CODE 77
                       ENVIRONMENT "${QUADEVO_TEST_ENV}")
endif()

# The MPI tests (tests/cli/test_mpi.cpp) start quadevo under this mpirun.
if(QUADEVO_BUILD_TESTS AND QUADEVO_MPIEXEC)
  target_compile_definitions(test_cli PRIVATE QUADEVO_MPIEXEC="${QUADEVO_MPIEXEC}")
endif()

# One fuzz target per parser (fuzz/fuzz_KIND.cpp), linked with what it parses.
# Without QUADEVO_FUZZ each is a replay tool, and the ctest fuzz_regressions_KIND
# runs it on the committed crash inputs (tests/data/fuzz/KIND) and the bad
# corpus (tests/data/bad/KIND): every one must return or throw InputError.
foreach(pair genome:quadevo_genome config:quadevo_config robot:quadevo_sim library:quadevo_adapt
             terrain:quadevo_sim checkpoint:quadevo_bp study:quadevo_study)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 kind)
  list(GET pair 1 lib)
  if(QUADEVO_FUZZ)
    add_executable(fuzz_${kind} fuzz/fuzz_${kind}.cpp)
    target_link_options(fuzz_${kind} PRIVATE -fsanitize=fuzzer)
  elseif(QUADEVO_BUILD_TESTS)
    add_executable(fuzz_${kind} fuzz/fuzz_${kind}.cpp fuzz/replay_main.cpp)
    add_test(NAME fuzz_regressions_${kind}
             COMMAND fuzz_${kind} ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/fuzz/${kind} ${CMAKE_CURRENT_SOURCE_DIR}/tests/data/bad/${kind})
    set_tests_properties(fuzz_regressions_${kind} PROPERTIES TIMEOUT ${QUADEVO_TEST_TIMEOUT} ENVIRONMENT "${QUADEVO_TEST_ENV}")
  else()
    continue()
  endif()
  target_include_directories(fuzz_${kind} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(fuzz_${kind} PRIVATE ${QUADEVO_WARNINGS})
  target_link_libraries(fuzz_${kind} PRIVATE ${lib})
endforeach()

# The scripts that build docs/ from result files are tested as they are run. Those that read run
# and study directories do so through the Python package (studies/results_io.py), so they run on
# the build tree's package (python_test_env: PYTHONPATH=build-dir/python) and exist only where it
# is built (not with QUADEVO_PYTHON=OFF, nor in a sanitizer or fuzz build); the others run everywhere.
if(QUADEVO_BUILD_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(python_test_env ${QUADEVO_TEST_ENV})
  if(QUADEVO_PYTHON_BUILD)
    list(APPEND python_test_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1"
         "QUADEVO_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}" "QUADEVO_BINARY=$<TARGET_FILE:quadevo>")
  else()
    message(STATUS "quadevo: no Python package, so no tests of the scripts that read runs and studies through it "
                   "(scripts_library_from_study, scripts_results_io, scripts_still_share, scripts_chain_table, "
                   "docs_slopes_chain, scripts_servo_compare, scripts_adapt_tune_table, scripts_servo_table, docs_transfer_servo, scripts_ground_table, docs_transfer_ground)")
  endif()
  # NAME SCRIPT ARGS...: a test of a script, run by Python 3 with the package when there is one.
  function(quadevo_script_test name script)
    add_test(NAME ${name} COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
    set_tests_properties(${name} PROPERTIES TIMEOUT ${QUADEVO_TEST_TIMEOUT} ENVIRONMENT "${python_test_env}")
  endfunction()
  set(script_src ${CMAKE_CURRENT_SOURCE_DIR})
  quadevo_script_test(scripts_bench_table tests/scripts/test_bench_table.py ${script_src})
  quadevo_script_test(docs_bench_tables tests/scripts/test_docs_bench_tables.py ${script_src})
  quadevo_script_test(docs_config_defaults tests/scripts/test_config_doc.py $<TARGET_FILE:quadevo> ${script_src})
  # The one-study scripts live beside their study (studies/STUDY/), with their tests, on fixtures of
  # their own (tests/data/scripts/NAME); the docs_ tests regenerate the committed tables under docs/results.
  quadevo_script_test(scripts_adapt_compare studies/adapt/test_adapt_compare.py ${script_src})
  quadevo_script_test(scripts_handover_table studies/adapt/test_handover_table.py ${script_src})
  quadevo_script_test(scripts_where_runs_end studies/adapt/test_where_runs_end.py ${script_src})
  quadevo_script_test(docs_adapt_tables studies/adapt/test_docs_tables.py ${script_src})
  quadevo_script_test(scripts_network_growth studies/network-growth/test_network_growth.py $<TARGET_FILE:quadevo> ${script_src})
  if(QUADEVO_PYTHON_BUILD)
    quadevo_script_test(scripts_library_from_study tests/scripts/test_library_from_study.py $<TARGET_FILE:quadevo> ${script_src})
    quadevo_script_test(scripts_results_io studies/test_results_io.py ${script_src})
    quadevo_script_test(scripts_still_share studies/levers/test_still_share.py ${script_src})
    quadevo_script_test(scripts_chain_table studies/slopes/test_chain_table.py ${script_src})
    quadevo_script_test(docs_slopes_chain studies/slopes/test_docs_chain.py ${script_src})
    quadevo_script_test(scripts_servo_compare studies/levers/test_servo_compare.py $<TARGET_FILE:quadevo> ${script_src})
    quadevo_script_test(scripts_adapt_tune_table studies/adapt-tune/test_test_table.py ${script_src})
    quadevo_script_test(scripts_adapt_tune_transfer_gaits studies/adapt-tune/test_transfer_gaits.py ${script_src})
    quadevo_script_test(scripts_servo_table studies/transfer/test_servo_table.py $<TARGET_FILE:quadevo> ${script_src})
    quadevo_script_test(docs_transfer_servo studies/transfer/test_docs_table.py $<TARGET_FILE:quadevo> ${script_src}
                        servo_table.py servo.md)
    quadevo_script_test(scripts_ground_table studies/transfer/test_ground_table.py $<TARGET_FILE:quadevo> ${script_src})
    quadevo_script_test(docs_transfer_ground studies/transfer/test_docs_table.py $<TARGET_FILE:quadevo> ${script_src}
                        ground_table.py ground.md)
  endif()
endif()

# The Python package's tests (tests/python): unittest files run by the package's
# interpreter on the build tree's package, beside the CLI they compare with.
if(QUADEVO_BUILD_TESTS AND QUADEVO_PYTHON_BUILD)
  foreach(name genome bad_input simulate config runs evolve)
    add_test(NAME python_${name}
             COMMAND Python3::Interpreter -m unittest -v test_${name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests/python)
    set_tests_properties(python_${name} PROPERTIES TIMEOUT ${QUADEVO_TEST_TIMEOUT} ENVIRONMENT "${python_test_env}")
  endforeach()
  # docs/python.md's tour, on the committed paper study (docs/results/paper) as the page shows it.
  add_test(NAME docs_python_tour COMMAND Python3::Interpreter -m unittest -v test_docs_tour
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests/python)
  set_tests_properties(docs_python_tour PROPERTIES TIMEOUT ${QUADEVO_TEST_TIMEOUT} ENVIRONMENT "${python_test_env}")
  add_test(NAME python_installed
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/install_python.sh ${CMAKE_BINARY_DIR}
                   $<TARGET_FILE:Python3::Interpreter> ${QUADEVO_PYTHON_INSTALL_DIR})
  set_tests_properties(python_installed PROPERTIES TIMEOUT ${QUADEVO_TEST_TIMEOUT} ENVIRONMENT "${QUADEVO_TEST_ENV}")
endif()

if(QUADEVO_BUILD_BENCH)
  find_package(benchmark QUIET)
  file(GLOB bsrcs CONFIGURE_DEPENDS bench/*.cpp)
  if(benchmark_FOUND AND bsrcs)
    add_executable(quadevo_bench ${bsrcs})
    target_link_libraries(quadevo_bench PRIVATE quadevo_bp benchmark::benchmark)
  endif()
endif()
