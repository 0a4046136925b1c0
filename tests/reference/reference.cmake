# The brute-force reference (tests/reference/brute_force.hpp) against the
# product's core quantities, exactly, on random small instances of every data
# representation.
olc_test(reference/test_reference.cpp reference)
# Every closed form of properties/bounds.hpp at hand-computed points, and the
# verdict logic of properties/verdict.hpp on hand-made checks.
olc_test(reference/test_closed_forms.cpp bounds)
olc_test(reference/test_verdict_logic.cpp verdicts)
