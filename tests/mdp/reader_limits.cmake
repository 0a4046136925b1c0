# The reader on hostile input: limits, I/O failures, one-line messages.
olc_test(test_reader_limits mdp/test_reader_limits.cpp mdp)
