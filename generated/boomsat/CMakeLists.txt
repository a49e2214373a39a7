# CMakeLists.txt -- the generated model "boomsat" as a C library target (generated -- do not edit)
# generator: "flexmex 0.1.0"
# template:  model.cmake.j2
#
# In a C or C++ project:
#   add_subdirectory(path/to/generated/boomsat flexmex_boomsat)
#   target_link_libraries(your_target PRIVATE flexmex::boomsat)
# gives boomsat.h on the include path and links boomsat.c, boomsat_jac.c (and libm).
cmake_minimum_required(VERSION 3.10)
project(flexmex_boomsat VERSION 0.1.0 LANGUAGES C)

add_library(flexmex_boomsat STATIC boomsat.c boomsat_jac.c)
add_library(flexmex::boomsat ALIAS flexmex_boomsat)
target_include_directories(flexmex_boomsat PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(flexmex_boomsat PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
find_library(FLEXMEX_BOOMSAT_LIBM m)
if(FLEXMEX_BOOMSAT_LIBM)
  target_link_libraries(flexmex_boomsat PUBLIC ${FLEXMEX_BOOMSAT_LIBM})
endif()
