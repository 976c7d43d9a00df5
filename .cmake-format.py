# cmake-format (Debian's 0.6): the house style of every CMake file git tracks, checked by
# the `format` test. Its defaults, at the C++ column limit; comments kept as written.
line_width = 96
tab_size = 2
enable_markup = False

# The project's own functions with keyword arguments, so that they are laid out as CMake's.
additional_commands = {
    "homogen_layer": {"pargs": 1, "kwargs": {"SOURCES": "*", "LINKS": "*", "PRIVATE": "*"}},
    "homogen_render": {"pargs": "3+", "kwargs": {"ALSO": "*"}},
    "homogen_renders": {"pargs": 2, "kwargs": {"FRAMES": 1, "LESSONS": "*", "ARGS": "*"}},
}
