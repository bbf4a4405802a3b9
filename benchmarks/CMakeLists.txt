# taut_bench and its peer plugins. Built by the top-level CMakeLists.txt with -DTAUT_BUILD_BENCHMARKS=ON
# (on by default in the Python build, which installs them inside the package, in taut/bin).
#
# The benchmark links only taut and Eigen. Each external solver is a plugin module loaded at run time
# (dlopen), built when its library is found here:
#   GLPK     Debian's libglpk-dev                      (apt-get install libglpk-dev)
#   qpOASES  PyPI's cmeel-qpoases, found via the cmeel prefix as Eigen is (pip install cmeel-qpoases)
#   DAQP     always: its C sources are vendored in third_party/daqp (MIT licence; see the README there)
# A plugin that was not built, or whose library is missing at run time, is reported as skipped.

add_executable(taut_bench taut_bench.cpp)
# structure matrix alone, without and with pulleys (not installed: run from the build tree)
add_executable(kinematics_bench kinematics_bench.cpp)
target_link_libraries(kinematics_bench PRIVATE taut)
# the stages of one Ouyang–Shang solve, timed apart (not installed either)
add_executable(kernel_stages_bench kernel_stages_bench.cpp)
target_link_libraries(kernel_stages_bench PRIVATE taut)
target_link_libraries(taut_bench PRIVATE taut ${CMAKE_DL_LIBS})
# taut_bench_count_loop stays in the dynamic symbol table, for callgrind's --toggle-collect on an
# installed (stripped) executable.
set_target_properties(taut_bench PROPERTIES ENABLE_EXPORTS ON)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _taut_bench_type)
target_compile_definitions(taut_bench PRIVATE
  "TAUT_BENCH_BUILD_INFO=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_taut_bench_type}}\"")

set(_taut_bench_peers ",")
set(_taut_bench_plugins)

# GLPK: no CMake package of its own; a header and a library.
find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY glpk)
if(GLPK_INCLUDE_DIR AND GLPK_LIBRARY)
  add_library(taut_peer_glpk MODULE peer_glpk.cpp)
  target_include_directories(taut_peer_glpk PRIVATE "${GLPK_INCLUDE_DIR}")
  target_link_libraries(taut_peer_glpk PRIVATE "${GLPK_LIBRARY}")
  list(APPEND _taut_bench_plugins taut_peer_glpk)
  string(APPEND _taut_bench_peers "glpk,")
  message(STATUS "taut_bench: GLPK peer on (${GLPK_LIBRARY})")
else()
  message(STATUS "taut_bench: GLPK not found, its peer is skipped (apt-get install libglpk-dev)")
endif()

# qpOASES from cmeel-qpoases (a shared library under <site-packages>/cmeel.prefix).
find_package(qpOASES CONFIG QUIET)
if(qpOASES_FOUND AND qpOASES_LIBRARY)
  add_library(taut_peer_qpoases MODULE peer_qpoases.cpp)
  target_include_directories(taut_peer_qpoases PRIVATE "${qpOASES_INCLUDE_DIR}")
  target_link_libraries(taut_peer_qpoases PRIVATE "${qpOASES_LIBRARY}")
  target_compile_definitions(taut_peer_qpoases PRIVATE "TAUT_QPOASES_VERSION=\"${qpOASES_VERSION}\"")
  # Installed in <site-packages>/taut/bin, the wheel's library is in <site-packages>/cmeel.prefix/lib.
  set_target_properties(taut_peer_qpoases PROPERTIES
    BUILD_RPATH "${qpOASES_LIBRARY_DIR}"
    INSTALL_RPATH "$ORIGIN/../../cmeel.prefix/lib;${qpOASES_LIBRARY_DIR}")
  list(APPEND _taut_bench_plugins taut_peer_qpoases)
  string(APPEND _taut_bench_peers "qpoases,")
  message(STATUS "taut_bench: qpOASES peer on (${qpOASES_LIBRARY})")
else()
  message(STATUS "taut_bench: qpOASES not found, its peer is skipped (pip install cmeel-qpoases)")
endif()

# DAQP from its vendored C sources, one static library linked into four plugins: LP and QP (H = I),
# each cold (working set reset per solve) and warm (kept), as peer_daqp.cpp explains.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/third_party/daqp/VERSION" _taut_daqp_version LIMIT_COUNT 1)
file(GLOB _taut_daqp_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/third_party/daqp/src/*.c")
enable_language(C)
add_library(taut_daqp STATIC ${_taut_daqp_sources})
target_include_directories(taut_daqp PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/third_party/daqp/include")
set_target_properties(taut_daqp PROPERTIES POSITION_INDEPENDENT_CODE ON C_STANDARD 99)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(taut_daqp PRIVATE -w)  # third-party code: its warnings are not ours
endif()
find_library(_taut_libm m)
if(_taut_libm)
  target_link_libraries(taut_daqp PUBLIC "${_taut_libm}")
endif()
foreach(_variant IN ITEMS "lp;0;0" "lp_warm;0;1" "qp;1;0" "qp_warm;1;1")
  list(GET _variant 0 _suffix)
  list(GET _variant 1 _qp)
  list(GET _variant 2 _warm)
  add_library(taut_peer_daqp_${_suffix} MODULE peer_daqp.cpp)
  target_link_libraries(taut_peer_daqp_${_suffix} PRIVATE taut_daqp)
  target_compile_definitions(taut_peer_daqp_${_suffix} PRIVATE TAUT_DAQP_QP=${_qp} TAUT_DAQP_WARM=${_warm}
    "TAUT_DAQP_VERSION=\"${_taut_daqp_version}\"")
  list(APPEND _taut_bench_plugins taut_peer_daqp_${_suffix})
  string(REPLACE "_" "-" _name "daqp_${_suffix}")
  string(APPEND _taut_bench_peers "${_name},")
endforeach()
message(STATUS "taut_bench: DAQP ${_taut_daqp_version} peers on (vendored sources)")

foreach(_plugin IN LISTS _taut_bench_plugins)
  set_target_properties(${_plugin} PROPERTIES PREFIX "" OUTPUT_NAME ${_plugin}
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  target_include_directories(${_plugin} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_features(${_plugin} PRIVATE cxx_std_17)
endforeach()
target_compile_definitions(taut_bench PRIVATE "TAUT_BENCH_PEERS=\"${_taut_bench_peers}\"")

if(TAUT_BUILD_PYTHON)
  install(TARGETS taut_bench RUNTIME DESTINATION taut/bin)
  if(_taut_bench_plugins)
    install(TARGETS ${_taut_bench_plugins} LIBRARY DESTINATION taut/bin)
  endif()
endif()
