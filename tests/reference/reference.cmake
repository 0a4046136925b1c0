# The brute-force reference (tests/reference/brute_force.hpp) against the
# product's core quantities, exactly, on random small instances of every data
# representation.
olc_test(test_reference reference/test_reference.cpp reference)
