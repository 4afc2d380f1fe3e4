# libcdem: all the logic. Each physics concern is a folder with its own CMakeLists.txt that adds
# its sources to the one library (target_sources), so folders can be worked on independently.
add_library(cdem STATIC)
target_include_directories(cdem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cdem PUBLIC Eigen3::Eigen GSL::gsl ${HDF5_C_LIBRARIES} CLI11::CLI11
                      OpenMP::OpenMP_CXX)
target_include_directories(cdem PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(cdem PUBLIC ${HDF5_C_DEFINITIONS})
target_compile_options(cdem PRIVATE -Wall -Wextra)

foreach(dir core io mesh model material interface contact fiber solver crack report)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
