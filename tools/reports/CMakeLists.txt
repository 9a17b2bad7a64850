# Reports: the correspondence tables of docs/morphing.md (pair_tables.cpp). Built with the project so that they keep
# compiling; run by hand, not by the tests.
add_executable(vkmorph_pair_tables pair_tables.cpp)
target_link_libraries(vkmorph_pair_tables PRIVATE vkmorph_mesh)
# What each output format costs a frame (encode_cost.cpp): the table in docs/performance.md.
add_executable(vkmorph_encode_cost encode_cost.cpp)
target_link_libraries(vkmorph_encode_cost PRIVATE vkmorph::vkmorph)
# A finer copy of a mesh, same surface (subdivide.cpp): the 100k-triangle pair of docs/performance.md.
add_executable(vkmorph_subdivide subdivide.cpp)
target_link_libraries(vkmorph_subdivide PRIVATE vkmorph_mesh)
# The morph pass against the reference morph, GPU and CPU time in one process (morph_cost.cpp): docs/performance.md.
add_executable(vkmorph_morph_cost morph_cost.cpp)
target_link_libraries(vkmorph_morph_cost PRIVATE vkmorph_internal)
