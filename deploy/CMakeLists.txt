# The programs that compose the rest: the reference runner (no DDS), the launcher and quadctl
# (the install rules and the Debian package: package.cmake, from the top level).
add_subdirectory(reference)  # quad_reference
add_subdirectory(launcher)   # quad_launch
add_subdirectory(quadctl)    # quadctl
