# --- cli tests (lead) ---
add_subdirectory(stuntman)
