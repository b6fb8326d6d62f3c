# The robot's controllers, one folder per skill (a folder joins once it has a CMakeLists.txt);
# their interface files are in assets/controllers/robot/. planar_biped/ holds the stages they share
# (gather.hpp, pose_feedback.hpp; headers only) on the toolkit's stuntman/biped/sagittal_biped.hpp.
stuntman_add_subdirectories()
