# Walks h deep: variability witnesses linear in h; a walk past the data's
# explicit segments or open-loop chunks refused as an input error.
olc_test(mdp/test_walk_length.cpp mdp properties)
