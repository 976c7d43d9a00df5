# homogen-compare: the golden tests' image comparison (common/compare.*) as a program for
# another project's CI; installed beside the lessons.
add_executable(homogen-compare main.cpp)
target_link_libraries(homogen-compare PRIVATE homogen_common homogen_warnings)
homogen_install(homogen-compare)
