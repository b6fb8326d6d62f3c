# The skeleton's controllers, one folder per skill (a folder joins once it has a CMakeLists.txt);
# their interface files are in assets/controllers/skeleton/. All of them use the biped toolkit.
stuntman_add_subdirectories()
