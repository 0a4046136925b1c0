# The chunk prefix tree at h = 10^5: no recursion h deep, memory linear in h.
olc_test(mdp/test_chunk_tree_depth.cpp mdp)
