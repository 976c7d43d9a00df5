# homogen-compare: the golden tests' image comparison (common/compare.*) as a program for
# another project's CI; installed beside the lessons.
add_executable(homogen-compare main.cpp)
target_link_libraries(homogen-compare PRIVATE homogen_compare homogen_lesson homogen_warnings)
# Beside the other programs' folders, so that ../lib/homogen/ holds the encoder module
# that writes its --diff (encoders.hpp), here as where it is installed.
set_target_properties(homogen-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                 ${PROJECT_BINARY_DIR}/tools)
add_dependencies(homogen-compare homogen-encoders)
homogen_install(homogen-compare)
