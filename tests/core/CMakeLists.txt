cdem_test(test_blend test_blend.cpp)
