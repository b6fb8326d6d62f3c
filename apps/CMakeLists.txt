add_subdirectory(stuntman)
