olc_test(properties/test_shortcuts.cpp def:ss properties)
