# The robot's controllers, one folder per skill (a folder joins once it has a CMakeLists.txt);
# their interface files are in assets/controllers/robot/. planar_biped/ holds their sagittal
# helpers (headers only).
stuntman_add_subdirectories()
