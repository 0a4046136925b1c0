# The reader on hostile input: limits, I/O failures, one-line messages.
olc_test(mdp/test_reader_limits.cpp mdp)
