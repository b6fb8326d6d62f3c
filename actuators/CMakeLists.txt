# subdirectories are added as they come
