# Limits in checked or saturating arithmetic (--max-chunks, the chunk count).
olc_test(properties/test_limit_arithmetic.cpp properties)
