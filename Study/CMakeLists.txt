# The Study tool is Python (study.py and its modules here); build/Study/Study runs it with the
# system Python (h5py, numpy, matplotlib from Debian) and finds the drivers of this build tree.
configure_file(Study.in ${CMAKE_CURRENT_BINARY_DIR}/Study @ONLY)
