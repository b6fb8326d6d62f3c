# ASan + UBSan over libraries, plugins and tests alike (set globally so nothing is missed).
if(STUNTMAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
