olc_test(test_shortcuts properties/test_shortcuts.cpp def:ss properties)
